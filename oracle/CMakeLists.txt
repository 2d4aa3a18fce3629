# oracle: scenarios turned into solver models, solver answers into plans (docs/model.md#models-oracles-and-bounds).
add_library(dta_oracle
  plan.cc
  firstfit.cc
  models.cc
  oracles.cc
  bounds.cc
  reduction.cc
  gap_study.cc
)
target_include_directories(dta_oracle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dta_oracle PUBLIC dta_model PRIVATE dta_build_flags nlohmann_json::nlohmann_json)
if(TARGET dta_solvers)
  target_link_libraries(dta_oracle PUBLIC dta_solvers)
endif()

if(DTA_BUILD_TESTS)
  dta_add_test(oracle_test
    SOURCES firstfit_test.cc models_test.cc oracles_test.cc gap_study_test.cc
    LIBS dta_oracle nlohmann_json::nlohmann_json)
endif()
