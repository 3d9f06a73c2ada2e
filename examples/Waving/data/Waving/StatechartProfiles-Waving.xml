<?xml version="1.0" encoding="utf-8"?>
<Profiles>
	<Profile name="YouBot">
		<Package name="Waving"/>
		<Profile name="YouBotSimulation"/>
	</Profile>
	<Profile name="Armar">
		<Package name="Waving"/>
		<Profile name="ArmarSimulation"/>
	</Profile>
</Profiles>
