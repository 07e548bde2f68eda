// face_relief.pov: a face-like relief under one of 45 light directions, seen from a camera
// turned by Camera_Angle degrees about the vertical axis. The stand-in for Yale Face Database B in
// the Gaussian experiment (paper §4.2); rendered by make_face_dataset.sh, which sets
//   Camera_Angle  degrees (Declare=Camera_Angle=...), and
//   Light_Index   0..44, or frame_number of an animation +KFI0 +KFF44.
// The lights are fixed to the face (as Yale B's dome is) on a 9 × 5 grid: azimuth −70° … 70° in
// steps of 17.5°, elevation −30° … 60° in steps of 22.5°. POV-Ray is left-handed, y up; the face
// looks along −z towards a camera at distance 6.
#version 3.7;
#ifndef (Camera_Angle) #declare Camera_Angle = 0; #end
#ifndef (Light_Index) #declare Light_Index = frame_number; #end
global_settings { assumed_gamma 1.0 }
background { rgb 0 }
#declare Azimuth = -70 + 17.5 * mod(Light_Index, 9);
#declare Elevation = -30 + 22.5 * div(Light_Index, 9);
camera {
  perspective
  location vrotate(<0, 0, -6>, <0, Camera_Angle, 0>)
  look_at <0, -0.05, 0>
  right x * 28 / 32  // the 28×32 crop of the paper
  up y
  angle 22
}
// A distant light (parallel rays): elevation about x first, then azimuth about y.
light_source { vrotate(<0, 0, -100>, <Elevation, Azimuth, 0>) rgb 1 parallel point_at <0, 0, 0> }
// A smooth union of soft components (positive: bumps, negative: hollows) on an egg-shaped head.
#declare Face = blob {
  threshold 0.5
  sphere { <0, 0, 0>, 1.4, 2 scale <0.78, 1.05, 0.75> }             // head
  sphere { <0, 0.5, -0.45>, 0.6, 0.35 }                             // forehead
  cylinder { <0, 0.16, -0.74>, <0, -0.2, -0.88>, 0.26, 0.75 }       // nose
  sphere { <0, -0.22, -0.86>, 0.2, 0.5 }                            // nose tip
  sphere { <0.11, -0.25, -0.74>, 0.16, 0.4 }                        // nostril wings
  sphere { <-0.11, -0.25, -0.74>, 0.16, 0.4 }
  sphere { <0.36, -0.14, -0.66>, 0.42, 0.45 }                       // cheeks
  sphere { <-0.36, -0.14, -0.66>, 0.42, 0.45 }
  cylinder { <-0.52, 0.33, -0.66>, <-0.1, 0.36, -0.76>, 0.18, 0.32 }  // brows
  cylinder { <0.1, 0.36, -0.76>, <0.52, 0.33, -0.66>, 0.18, 0.32 }
  sphere { <0.28, 0.16, -0.84>, 0.3, -1.1 }                         // eye sockets
  sphere { <-0.28, 0.16, -0.84>, 0.3, -1.1 }
  sphere { <0.28, 0.15, -0.6>, 0.16, 0.7 }                          // eyeballs
  sphere { <-0.28, 0.15, -0.6>, 0.16, 0.7 }
  cylinder { <-0.2, -0.47, -0.82>, <0.2, -0.47, -0.82>, 0.12, -0.8 } // mouth line
  cylinder { <-0.18, -0.41, -0.74>, <0.18, -0.41, -0.74>, 0.12, 0.3 } // upper lip
  cylinder { <-0.16, -0.55, -0.72>, <0.16, -0.55, -0.72>, 0.13, 0.32 } // lower lip
  sphere { <0, -0.8, -0.5>, 0.45, 0.5 }                             // chin
  pigment { rgb 0.8 }
  finish { ambient 0.03 diffuse 0.9 specular 0.15 roughness 0.05 }
}
object { Face }
