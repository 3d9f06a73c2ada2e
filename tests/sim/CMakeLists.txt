# Simulation tests (label sim): the ODE world, the robot models, the components over it, and the
# pick-and-place chart run end to end by scc.
add_executable(scc_sim_tests JointControlTest.cpp DeterminismTest.cpp GraspTest.cpp RobotModelTest.cpp
                             ShippedRobotsTest.cpp SimComponentsTest.cpp
                             ConditionOrTest.cpp TcpControlTest.cpp
                             PushTest.cpp WrenchFilterTest.cpp RestingObjectTest.cpp
                             ComplianceTest.cpp)
target_link_libraries(scc_sim_tests PRIVATE scc_sim_units GTest::gtest_main)
target_compile_definitions(scc_sim_tests PRIVATE SCC_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
scc_warnings(scc_sim_tests)
gtest_discover_tests(scc_sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim TIMEOUT 120)

add_test(NAME sim.pick-and-place
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pick-and-place.sh $<TARGET_FILE:scc> ${PROJECT_SOURCE_DIR} ${SCC_EXAMPLE_PLUGIN_DIR})
set_tests_properties(sim.pick-and-place PROPERTIES LABELS sim TIMEOUT 180)

add_test(NAME sim.skills
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/skills.sh $<TARGET_FILE:scc> ${PROJECT_SOURCE_DIR} ${SCC_EXAMPLE_PLUGIN_DIR})
set_tests_properties(sim.skills PROPERTIES LABELS sim TIMEOUT 180)

# The waving chart of examples/Waving on two robots (one chart, two profiles), checked on the
# joint trajectory that --sim-record writes; and ArmarX scenario files (--scenario).
add_test(NAME sim.waving
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/waving.sh $<TARGET_FILE:scc> ${PROJECT_SOURCE_DIR} ${SCC_EXAMPLE_PLUGIN_DIR})
set_tests_properties(sim.waving PROPERTIES LABELS sim TIMEOUT 180)
add_test(NAME sim.scenario
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scenario.sh $<TARGET_FILE:scc> ${PROJECT_SOURCE_DIR} ${SCC_EXAMPLE_PLUGIN_DIR})
set_tests_properties(sim.scenario PROPERTIES LABELS sim TIMEOUT 180)

# ZeroForce under a scripted push on the iCub's hand: the TCP yields along the push, and stays
# without ZeroForce (tests/sim/scenes/icub-push-hand.scene.json).
add_test(NAME sim.zero-force-yields
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/zero-force.sh $<TARGET_FILE:scc> ${PROJECT_SOURCE_DIR} ${SCC_EXAMPLE_PLUGIN_DIR})
set_tests_properties(sim.zero-force-yields PROPERTIES LABELS sim TIMEOUT 180)

# Skills of examples/RobotSkills (its README): MoveJoints' velocity mode, LookTo (HeadGroup), and
# GraspObject / PlaceObject in the pick and place by ARMAR (PickAndPlaceAt), each checked on the
# physical result (the recorded joint trajectory, the camera's gaze from the URDF, the sim's
# object pose).
foreach(skill move-joints-velocity look-to armar-pick-and-place)
  add_test(NAME sim.${skill}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${skill}.sh $<TARGET_FILE:scc> ${PROJECT_SOURCE_DIR} ${SCC_EXAMPLE_PLUGIN_DIR})
  set_tests_properties(sim.${skill} PROPERTIES LABELS sim TIMEOUT 180)
endforeach()

# GraspObject / PlaceObject on the iCub with the profile ICubSimulation (PickAndPlace to two places,
# a place and a cube out of reach), checked on the sim's object pose.
add_test(NAME sim.icub-pick-and-place
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/icub-pick-and-place.sh $<TARGET_FILE:scc> ${PROJECT_SOURCE_DIR} ${SCC_EXAMPLE_PLUGIN_DIR})
set_tests_properties(sim.icub-pick-and-place PROPERTIES LABELS sim TIMEOUT 180)

# VisualServo on the iCub (to a still and to a pushed cube, a timeout, an unknown object), and the
# reactive grasp of paper figure 14 checked on its trace.
add_test(NAME sim.visual-servo
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/visual-servo.sh $<TARGET_FILE:scc> ${PROJECT_SOURCE_DIR} ${SCC_EXAMPLE_PLUGIN_DIR})
set_tests_properties(sim.visual-servo PROPERTIES LABELS sim TIMEOUT 180)
add_test(NAME sim.reactive-grasp
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reactive-grasp.sh $<TARGET_FILE:scc> ${PROJECT_SOURCE_DIR} ${SCC_EXAMPLE_PLUGIN_DIR})
set_tests_properties(sim.reactive-grasp PROPERTIES LABELS sim TIMEOUT 180)
