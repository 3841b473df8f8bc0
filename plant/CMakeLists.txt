# The vehicle's physics (pure): rigid body, rotors, surroundings, sensors, failsafe, crash.
quad_pure_library(quad_plant
  SOURCES src/rigid_body.cc src/rotors.cc src/rotor_body.cc src/plant_model.cc src/dryden.cc
    src/environment.cc src/sensors.cc src/failsafe.cc src/crash.cc
  DEPS quad_math)
