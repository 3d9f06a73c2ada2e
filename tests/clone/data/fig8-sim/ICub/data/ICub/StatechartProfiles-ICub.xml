<?xml version="1.0" encoding="utf-8"?>
<Profiles>
	<Profile name="ICub">
		<Package name="ICub"/>
		<Profile name="ICubSimulation"/>
	</Profile>
</Profiles>

