<?xml version="1.0" encoding="utf-8"?>
<!-- Pick and place on the simulated robots (scene files in ../robots): the chart must end in
     Success with the object held on the way, and the object must lie at the place at the end,
     in the chart's output and in the simulation itself. The place of the YouBot's cube is 260 mm
     from its first joint (x = 150 mm), turned by -0.5 rad, on the table (z = 120 mm).
     The skills' plugins are built into build/examples/plugins: give scc test that folder as its
     plugin path (README.md, "Testing statecharts"). -->
<StatechartTests>
	<StatechartTest name="YouBotPlacesTheCube" group="source/RobotSkills/statecharts/PickAndPlaceGroup/PickAndPlaceGroup.scgxml" state="PickAndPlace" scene="../robots/youbot-table.scene.json" timeoutMs="120000">
		<ExpectEndState name="Success"/>
		<ExpectOutput name="heldObject" value='"cube"'/>
		<ExpectOutput name="objectPosition" value='{"x":378.2,"y":-124.7,"z":120}' tolerance="15"/>
		<ExpectObject name="cube" position='{"x":378.2,"y":-124.7,"z":120}' tolerance="15"/>
		<ExpectJoint name="arm_joint_1" value="-0.5" tolerance="0.02"/>
		<ExpectVisits state="Pick/Grasp" count="1"/>
		<ExpectVisits state="Put/Release" count="1"/>
	</StatechartTest>
	<StatechartTest name="ArmarPlacesTheBoxToTheLeft" group="source/RobotSkills/statecharts/PickAndPlaceGroup/PickAndPlaceGroup.scgxml" state="PickAndPlaceAt" scene="../robots/armar-table.scene.json" profile="ArmarSimulation" timeoutMs="120000">
		<Input name="object" value='"box"'/>
		<Input name="place" value='{"x":1550,"y":400,"z":950}'/>
		<ExpectEndState name="Success"/>
		<ExpectOutput name="heldObject" value='"box"'/>
		<ExpectObject name="box" position='{"x":1550,"y":400,"z":950}' tolerance="15"/>
		<ExpectVisits state="Drive" count="1"/>
		<ExpectVisits state="CheckHeld" count="1"/>
	</StatechartTest>
</StatechartTests>
