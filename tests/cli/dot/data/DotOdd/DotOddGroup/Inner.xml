<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Inner" uuid="D0D0D0D0-0000-4000-8000-000000000002" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="x" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="(start)" refuuid="D0D0D0D0-0000-4000-8000-000000000003"/>
		<EndState name="Success" event="Success"/>
	</Substates>
	<Events/>
	<StartState substateName="(start)">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="x" to="x"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="(start)" to="Success" eventName="Done">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

