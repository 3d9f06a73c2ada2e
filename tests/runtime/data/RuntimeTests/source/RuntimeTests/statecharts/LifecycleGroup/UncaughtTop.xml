<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="UncaughtTop" uuid="CEC10A7E-4E1C-4087-B20D-471B09054B39" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="where" type="::armarx::StringVariantData" docType="string" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"onEnter"}}' docValue="onEnter"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="Risky" refuuid="A9690DD0-2310-441C-B124-A2B3E40F8932" left="100" top="200" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="250" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Risky">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="where" to="where"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Risky" to="Success" eventName="Ok">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

