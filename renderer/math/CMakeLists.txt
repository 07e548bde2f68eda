# math/: SO(n) powers (eqs. 1-13), splines, Gaussians (eqs. 16-20).
ndrender_add_layer(math
  SOURCES
    bhattacharyya.cpp
    easing.cpp
    eigen_decompositions.cpp
    gaussian.cpp
    gaussian_interpolation.cpp
    gaussian_io.cpp
    gaussian_path.cpp
    gaussian_slice.cpp
    haar_rotation.cpp
    hyperplane_path.cpp
    json_matrix.cpp
    matrix_io.cpp
    guided_search.cpp
    plane_geodesic.cpp
    projection_pursuit.cpp
    orthonormal_complement.cpp
    pose_path.cpp
    relative_turn.cpp
    rotation_check.cpp
    rotation_power.cpp
    rotation_spline.cpp
  PUBLIC ndrender::core Eigen3::Eigen)

# Eigen's decompositions, compiled once for the whole project (eigen_decompositions.h): the longest
# translation unit of the library, so not in a unity batch, where it would make one batch the
# build's longest step; alone, it compiles beside the others.
set_source_files_properties(eigen_decompositions.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# Size checks on every Eigen assignment, in every translation unit that uses Eigen alike.
target_compile_definitions(ndrender_math PUBLIC EIGEN_NO_AUTOMATIC_RESIZING)
