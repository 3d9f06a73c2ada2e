<?xml version="1.0" encoding="utf-8"?>
<!-- The waving chart of the paper's figures 12 and 13 on two robots: one chart, two profiles
     (which joint waves, between which angles). It waves out and back in until the counter says
     `waves`, then lowers the arm to the final pose: N times out, N-1 times back in.
     The skills (MoveJoints) are in ../RobotSkills, their plugins in build/examples/plugins: give
     scc test that folder as its plugin path (README.md, "Testing statecharts"). -->
<StatechartTests>
	<PackagePath dir="../RobotSkills"/>
	<StatechartTest name="YouBotWavesThreeTimes" group="source/Waving/statecharts/WavingGroup/WavingGroup.scgxml" state="Waving" robot="../robots/youbot.urdf" profile="YouBotSimulation" timeoutMs="120000">
		<ExpectEndState name="Success"/>
		<ExpectOutput name="waved" value="3"/>
		<ExpectVisits state="WaveOut" count="3"/>
		<ExpectVisits state="WaveIn" count="2"/>
		<ExpectVisits state="FinalPose" count="1"/>
		<ExpectJoint name="arm_joint_4" value="0" tolerance="0.03"/>
	</StatechartTest>
	<StatechartTest name="ArmarWavesFiveTimes" group="source/Waving/statecharts/WavingGroup/WavingGroup.scgxml" state="Waving" robot="../robots/armar.urdf" profile="ArmarSimulation" timeoutMs="120000">
		<Input name="waves" value="5"/>
		<ExpectEndState name="Success"/>
		<ExpectOutput name="waved" value="5"/>
		<ExpectVisits state="Waving/WaveOut" count="5"/>
		<ExpectVisits state="Waving/WaveIn" count="4"/>
		<ExpectJoint name="Elbow L" value="-0.9" tolerance="0.03"/>
	</StatechartTest>
	<StatechartTest name="ArmarWavesInItsScenario" group="source/Waving/statecharts/WavingGroup/WavingGroup.scgxml" state="Waving" scenario="scenarios/WavingSim/WavingSim.scx" profile="ArmarSimulation" timeoutMs="120000">
		<ExpectEndState name="Success"/>
		<ExpectOutput name="waved" value="3"/>
		<ExpectJoint name="Elbow L" value="-0.9" tolerance="0.03"/>
	</StatechartTest>
</StatechartTests>
