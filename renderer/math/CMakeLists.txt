# math/: SO(n) powers (eqs. 1-13), splines, Gaussians (eqs. 16-20).
ndrender_add_layer(math
  SOURCES
    bhattacharyya.cpp
    dense_kernels.cpp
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

# The AVX2 and FMA copy of the dense kernels (dense_kernels.h): x86-64 builds with SIMD only, in a
# translation unit of its own (a unity batch would mix its renamed Eigen with the baseline's).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NDRENDER_SIMD)
  target_sources(ndrender_math PRIVATE dense_kernels_avx2.cpp)
  set_source_files_properties(dense_kernels_avx2.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
                              COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(dense_kernels.cpp PROPERTIES COMPILE_DEFINITIONS
                              NDRENDER_DENSE_KERNELS_AVX2=1)
endif()
