# The example groups with C++ user code are built through scc_add_statechart_group, like any
# user's group; their plugins go to one folder that `scc run --plugin-path` and the tests use.
set(SCC_EXAMPLE_PLUGIN_DIR ${CMAKE_BINARY_DIR}/examples/plugins CACHE INTERNAL "")

scc_add_statechart_group(StatisticsGroupPlugin
  GROUP Statistics/source/Statistics/statecharts/StatisticsGroup/StatisticsGroup.scgxml
  OUTPUT_DIRECTORY ${SCC_EXAMPLE_PLUGIN_DIR})
scc_warnings(StatisticsGroupPlugin)

# The robot skill library (examples/RobotSkills): skills on the simulated robots of
# examples/robots (scc run --scene), and the pick-and-place chart that uses them.
foreach(group MotionControlGroup HandGroup PlatformGroup PickAndPlaceGroup TCPControlGroup)
  scc_add_statechart_group(${group}Plugin
    GROUP RobotSkills/source/RobotSkills/statecharts/${group}/${group}.scgxml
    OUTPUT_DIRECTORY ${SCC_EXAMPLE_PLUGIN_DIR})
  scc_warnings(${group}Plugin)
endforeach()

# The head's skills (LookTo): a wrapper group of its own, so charts that look somewhere depend on
# HeadGroup, not on the kinematic unit and the robot state (paper 4.3).
scc_add_statechart_group(HeadGroupPlugin
  GROUP RobotSkills/source/RobotSkills/statecharts/HeadGroup/HeadGroup.scgxml
  OUTPUT_DIRECTORY ${SCC_EXAMPLE_PLUGIN_DIR})
scc_warnings(HeadGroupPlugin)
# VisualServo and the reactive grasp of paper figure 14 (a force condition around the servo).
scc_add_statechart_group(VisualServoGroupPlugin
  GROUP RobotSkills/source/RobotSkills/statecharts/VisualServoGroup/VisualServoGroup.scgxml
  OUTPUT_DIRECTORY ${SCC_EXAMPLE_PLUGIN_DIR})
scc_warnings(VisualServoGroupPlugin)
