<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="MeasureTop" uuid="1CE00000-0000-4000-8000-000000000032" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="blob" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="echo" type="::armarx::StringVariantData" docType="string" optional="no"/>
		<Parameter name="length" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<EndState name="Success" event="Success" left="500" top="200" boundingSquareSize="200"/>
		<RemoteState name="Measure" refuuid="1CE00000-0000-4000-8000-000000000031" proxyName="IceRemoteGroupRemoteStateOfferer" left="100" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Measure">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="blob" to="blob"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Measure" to="Success" eventName="Done">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="echo" to="echo"/>
				<ParameterMapping sourceType="Output" from="length" to="length"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>
