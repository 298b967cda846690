add_library(fb_learning
  action_table.cpp
  q_network.cpp
  replay.cpp
  dqn_agent.cpp
  model_file.cpp
  curriculum.cpp
  trainer.cpp
  dqn_controller.cpp
  greedy_network.cpp
  runtime.cpp)
target_include_directories(fb_learning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb_learning PUBLIC fb_world ${TORCH_LIBRARIES} Threads::Threads PRIVATE fb_warnings)
