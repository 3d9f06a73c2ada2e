<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Mid2" uuid="877CB1CF-5B64-49FF-9E2B-6AF7AE227BF1" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="a" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":1}}' docValue="1"/>
		</Parameter>
		<Parameter name="b" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":2}}' docValue="2"/>
		</Parameter>
		<Parameter name="c" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":3}}' docValue="3"/>
		</Parameter>
		<Parameter name="d" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":4}}' docValue="4"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="Ping" refuuid="5FA5C4D9-BB71-4895-86C5-6AFFBBCBB952" left="100" top="200" boundingSquareSize="100"/>
		<LocalState name="Pong" refuuid="5FA5C4D9-BB71-4895-86C5-6AFFBBCBB952" left="250" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Never"/>
	</Events>
	<StartState substateName="Ping">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="a" to="a"/>
			<ParameterMapping sourceType="Parent" from="b" to="b"/>
			<ParameterMapping sourceType="Parent" from="c" to="c"/>
			<ParameterMapping sourceType="Parent" from="d" to="d"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Ping" to="Pong" eventName="Go">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="a" to="a"/>
				<ParameterMapping sourceType="Parent" from="b" to="b"/>
				<ParameterMapping sourceType="Parent" from="c" to="c"/>
				<ParameterMapping sourceType="Parent" from="d" to="d"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Pong" to="Ping" eventName="Go">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="a" to="a"/>
				<ParameterMapping sourceType="Parent" from="b" to="b"/>
				<ParameterMapping sourceType="Parent" from="c" to="c"/>
				<ParameterMapping sourceType="Parent" from="d" to="d"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

