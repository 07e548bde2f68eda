# experiment/: the paper's section 4.2 experiment.
ndrender_add_layer(experiment
  SOURCES
    gaussian_experiment.cpp
    gaussian_fit.cpp
    line_plot.cpp
    pca.cpp
    sample_set.cpp
  PUBLIC ndrender::encode ndrender::math ndrender::geometry
  PRIVATE ndrender::overlay PkgConfig::CAIRO)
