<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="FailingSkill" uuid="3E5A0C1B-7D2F-4B8E-9A64-1C0F5D7E2B31" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="where" type="::armarx::StringVariantData" docType="string" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"onEnter"}}' docValue="onEnter"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="caught" type="::armarx::BoolVariantData" docType="bool" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<EndState name="Failure" event="Failure" left="100" top="200" boundingSquareSize="100"/>
		<LocalState name="Risky" refuuid="A9690DD0-2310-441C-B124-A2B3E40F8932" left="250" top="200" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="400" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Risky">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="where" to="where"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Risky" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Risky" to="Success" eventName="Ok">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

