quad_process(quad_recorder SOURCES recorder_main.cc recorder_setup.cc fault_desk.cc
  LIBS quad_recorder_service quad_recording quad_mcap_recording quad_assembly quad_views quad_web
       quad_deployment)
