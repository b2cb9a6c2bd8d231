wg_module(grasp
  SOURCES grasp.cc contact_model.cc wrench_space.cc quality.cc quality_bound.cc task_wrenches.cc
          selection.cc task_selection.cc contacts_json.cc grasp_database.cc hull_blob.cc
          preload_quality.cc plane_batch.cc candidate_symmetry.cc
  DEPS wg_core Qhull::qhullcpp Qhull::qhull_r Eigen3::Eigen nlohmann_json::nlohmann_json SQLite::SQLite3 ZLIB::ZLIB Threads::Threads glpk)
