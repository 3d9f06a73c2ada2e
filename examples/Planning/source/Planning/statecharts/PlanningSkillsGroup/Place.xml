<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Place" uuid="9A11E000-0000-4000-8000-000000000023" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="object" type="::armarx::StringVariantData" docType="string" optional="no"/>
		<Parameter name="height" type="::armarx::FloatVariantData" docType="float" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Success" event="Success" left="500" top="200" boundingSquareSize="150"/>
		<RemoteState name="Work" refuuid="5CC0A17E-0000-4000-8000-000000000001" proxyName="SccUtilityRemoteStateOfferer" left="100" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Work">
		<ParameterMappings>
			<ParameterMapping sourceType="Value" from="" to="durationMs" value='1'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Work" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>
