<?xml version="1.0" encoding="utf-8"?>
<!-- Per-robot defaults of the skill library (paper 4.4): a chart written for one robot runs on
     another with a different profile. Defaults without a profile are the ARMAR-like robot's names. -->
<Profiles>
	<Profile name="YouBot">
		<Package name="RobotSkills"/>
		<Profile name="YouBotSimulation"/>
	</Profile>
	<Profile name="Armar">
		<Package name="RobotSkills"/>
		<Profile name="ArmarSimulation"/>
	</Profile>
	<Profile name="ICub">
		<Package name="RobotSkills"/>
		<Profile name="ICubSimulation"/>
	</Profile>
</Profiles>
