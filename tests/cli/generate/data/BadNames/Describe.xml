<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Describe" uuid="C8DC9B67-B78C-4BB6-97EB-4442D83E9AD1" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="values" type="::armarx::SingleTypeVariantListBase(::armarx::FloatVariantData)" docType="List(float)" optional="no">
			<DefaultValue value='{"array":[{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":1.0}},{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":2.0}},{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":6.0}}],"type":"::armarx::SingleTypeVariantListBase"}' docValue="1\n2\n6"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="maximum" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="mean" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="summary" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<EndState name="NoData" event="NoData" left="500" top="400" boundingSquareSize="200"/>
		<EndState name="Success" event="Success" left="500" top="100" boundingSquareSize="200"/>
		<LocalState name="Summarize" refuuid="D1DEC1C5-546C-4858-B575-B19F0C1C16C3" left="100" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Summarize">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="values" to="values"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Summarize" to="NoData" eventName="Empty">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Summarize" to="Success" eventName="Done">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="maximum" to="maximum"/>
				<ParameterMapping sourceType="Output" from="mean value" to="mean"/>
				<ParameterMapping sourceType="Output" from="summary" to="summary"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>

