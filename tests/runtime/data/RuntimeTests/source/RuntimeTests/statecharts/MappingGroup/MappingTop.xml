<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="MappingTop" uuid="0683B71B-B7A3-4631-AACE-7499A61ABE10" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="inValue" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":7}}' docValue="7"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="datafield" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="fromEvent" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="fromLocal" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="fromOutput" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="fromParentInput" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="fromValue" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="localAtExit" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters>
		<Parameter name="local" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</LocalParameters>
	<Substates>
		<LocalState name="First" refuuid="21C8DAD4-123C-47C8-B977-F07D97D11882" left="100" top="200" boundingSquareSize="100"/>
		<LocalState name="Second" refuuid="F31B4E7D-6BFF-42B6-BEF4-EEC381DD7E5E" left="250" top="200" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="400" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="First">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="inValue" to="in"/>
			<ParameterMapping sourceType="Value" from="" to="offset" value='5'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="First" to="Second" eventName="Produced">
			<ParameterMappings>
				<ParameterMapping sourceType="Output" from="out" to="a"/>
				<ParameterMapping sourceType="Event" from="carried" to="b"/>
				<ParameterMapping sourceType="Parent" from="inValue" to="c"/>
				<ParameterMapping sourceType="Value" from="" to="d" value='3'/>
				<ParameterMapping sourceType="Parent" from="local" to="e"/>
				<ParameterMapping sourceType="DataField" from="Robot.joints.Elbow" to="fromDatafield"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal>
				<ParameterMapping sourceType="Output" from="out" to="local"/>
			</ParameterMappingsToParentsLocal>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Second" to="Success" eventName="Done">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="ra" to="fromOutput"/>
				<ParameterMapping sourceType="Output" from="rb" to="fromEvent"/>
				<ParameterMapping sourceType="Output" from="rc" to="fromParentInput"/>
				<ParameterMapping sourceType="Output" from="rd" to="fromValue"/>
				<ParameterMapping sourceType="Output" from="re" to="fromLocal"/>
				<ParameterMapping sourceType="Parent" from="local" to="localAtExit"/>
				<ParameterMapping sourceType="Output" from="rDatafield" to="datafield"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>

