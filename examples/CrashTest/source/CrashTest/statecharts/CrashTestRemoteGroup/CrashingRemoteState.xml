<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="CrashingRemoteState" uuid="C4A5B7E5-0000-4000-8000-000000000002" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="afterMs" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="mode" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Crash" refuuid="5CC0A17E-0000-4000-8000-000000000005" proxyName="SccUtilityRemoteStateOfferer" left="300" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Crash">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="afterMs" to="afterMs"/>
			<ParameterMapping sourceType="Parent" from="mode" to="mode"/>
		</ParameterMappings>
	</StartState>
	<Transitions/>
</State>
