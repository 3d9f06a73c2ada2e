<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="CallHold" uuid="1CE00000-0000-4000-8000-000000000011" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="marker" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Hold" refuuid="1CE00000-0000-4000-8000-000000000002" proxyName="IceRemoteGroupRemoteStateOfferer" left="300" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Hold">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="marker" to="marker"/>
		</ParameterMappings>
	</StartState>
	<Transitions/>
</State>
