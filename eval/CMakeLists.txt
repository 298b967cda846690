add_library(fb_eval registry.cpp presets.cpp shield_params.cpp builtin_controllers.cpp evaluator.cpp comparison.cpp difficulty.cpp statistics.cpp report.cpp figures.cpp ompl_log.cpp benchmark_db.cpp)
target_compile_definitions(fb_eval PRIVATE FB_VERSION="${PROJECT_VERSION}")
target_include_directories(fb_eval PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb_eval PUBLIC fb_world fb_learning fb_baselines fb_planners fb_shield PRIVATE PkgConfig::CAIRO PkgConfig::SQLITE3 fb_ompl fb_warnings)
