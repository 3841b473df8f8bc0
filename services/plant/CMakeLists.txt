quad_process(quad_plant SOURCES plant_main.cc plant_process.cc plant_loop.cc plant_report.cc)
