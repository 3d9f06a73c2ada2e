<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="ConditionOverIce" uuid="1CE00000-0000-4000-8000-0000000000D4" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="hand" type="::armarx::StringVariantData" docType="string" optional="no"/>
		<Parameter name="finger" type="::armarx::StringVariantData" docType="string" optional="no"/>
		<Parameter name="openedAbove" type="::armarx::FloatVariantData" docType="float" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="before" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="atEvent" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="pid" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Hand" refuuid="1CE00000-0000-4000-8000-0000000000D3" proxyName="IceSimHandGroupRemoteStateOfferer" left="100" top="200" boundingSquareSize="200"/>
		<EndState name="Success" event="Success" left="500" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Hand">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="hand" to="hand"/>
			<ParameterMapping sourceType="Parent" from="finger" to="finger"/>
			<ParameterMapping sourceType="Parent" from="openedAbove" to="openedAbove"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Hand" to="Success" eventName="Opened">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="before" to="before"/>
				<ParameterMapping sourceType="Output" from="atEvent" to="atEvent"/>
				<ParameterMapping sourceType="Output" from="pid" to="pid"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>
