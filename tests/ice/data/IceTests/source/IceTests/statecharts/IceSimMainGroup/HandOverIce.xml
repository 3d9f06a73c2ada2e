<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="HandOverIce" uuid="1CE00000-0000-4000-8000-0000000000D2" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="hand" type="::armarx::StringVariantData" docType="string" optional="no"/>
		<Parameter name="finger" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="opened" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="closed" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="pid" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Hand" refuuid="1CE00000-0000-4000-8000-0000000000D1" proxyName="IceSimHandGroupRemoteStateOfferer" left="100" top="200" boundingSquareSize="200"/>
		<EndState name="Success" event="Success" left="500" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Hand">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="hand" to="hand"/>
			<ParameterMapping sourceType="Parent" from="finger" to="finger"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Hand" to="Success" eventName="Done">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="opened" to="opened"/>
				<ParameterMapping sourceType="Output" from="closed" to="closed"/>
				<ParameterMapping sourceType="Output" from="pid" to="pid"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>
