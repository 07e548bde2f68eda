# geometry/: polytopes, meshes, OFF and point files.
ndrender_add_layer(geometry
  SOURCES
    cell120.cpp
    cell24.cpp
    cell600.cpp
    cross_polytope.cpp
    even_permutations.cpp
    explicit_mesh.cpp
    mesh_arrays.cpp
    gaussian_ellipsoid_template.cpp
    hypercube.cpp
    mesh_file_limits.cpp
    mesh_limits.cpp
    off_color.cpp
    off_reader.cpp
    point_columns_reader.cpp
    point_set_reader.cpp
    point_table.cpp
    polytope_faces.cpp
    polytope_facets.cpp
    polytope_section.cpp
    shortest_edges.cpp
    shrunk_cells.cpp
    simplex.cpp
    token_lines.cpp
  PUBLIC ndrender::core Eigen3::Eigen)
