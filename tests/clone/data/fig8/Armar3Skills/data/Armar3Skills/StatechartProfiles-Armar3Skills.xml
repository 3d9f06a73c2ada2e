<?xml version="1.0" encoding="utf-8"?>
<Profiles>
	<Profile name="Armar3Base">
		<Package name="Armar3Skills"/>
		<Profile name="Armar3Simulation"/>
	</Profile>
</Profiles>

