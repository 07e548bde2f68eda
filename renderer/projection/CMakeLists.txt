# projection/: view transform, the perspective chain (eqs. 14-15), framing, frame geometry, trails.
ndrender_add_layer(projection
  SOURCES
    arc_curve.cpp
    drawn_mesh.cpp
    eye_clearance.cpp
    frame_geometry.cpp
    framing.cpp
    projection_chain.cpp
    trail.cpp
    view_transform.cpp
  PUBLIC ndrender::scene)
