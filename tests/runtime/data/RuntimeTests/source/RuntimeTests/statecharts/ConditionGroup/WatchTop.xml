<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="WatchTop" uuid="DBE8F6CE-A601-4193-9A38-C559DA8F6220" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="threshold" type="::armarx::FloatVariantData" docType="float" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":10.0}}' docValue="10.0"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Success" event="Success" left="100" top="200" boundingSquareSize="100"/>
		<LocalState name="Watch" refuuid="247D9171-0CE3-440A-BD63-BEC4B56E433F" left="250" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Watch">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="threshold" to="threshold"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Watch" to="Success" eventName="Triggered">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

