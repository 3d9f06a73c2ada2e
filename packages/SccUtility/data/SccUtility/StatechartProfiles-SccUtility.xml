<?xml version="1.0" encoding="utf-8"?>
<Profiles>
	<Profile name="Armar3Base">
		<Package name="SccUtility"/>
		<Profile name="Armar3Simulation"/>
		<Profile name="Armar3Real"/>
	</Profile>
</Profiles>

