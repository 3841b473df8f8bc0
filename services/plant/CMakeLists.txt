quad_process(quad_plant SOURCES plant_main.cc)
