<?xml version="1.0" encoding="utf-8"?>
<Profiles>
	<Profile name="TableHeightRobot">
		<Package name="TableHeight"/>
		<Profile name="TableHeightSimulation"/>
		<Profile name="TableHeightReal"/>
	</Profile>
</Profiles>

