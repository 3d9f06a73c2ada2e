<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Steps" uuid="5CC0F022-0000-4000-8000-00000000A002" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Done" event="Success" left="610" top="250" boundingSquareSize="150"/>
		<LocalState name="First" refuuid="5CC0F022-0000-4000-8000-00000000A001" left="40" top="250" boundingSquareSize="150"/>
		<LocalState name="Second" refuuid="5CC0F022-0000-4000-8000-00000000A001" left="230" top="250" boundingSquareSize="150"/>
		<LocalState name="Third" refuuid="5CC0F022-0000-4000-8000-00000000A001" left="420" top="250" boundingSquareSize="150"/>
	</Substates>
	<Events>
		<Event name="Success"/>
	</Events>
	<StartState substateName="First">
		<ParameterMappings>
			<ParameterMapping sourceType="Value" from="" to="label" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"one"}}'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="First" to="Second" eventName="Next">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Second" to="Third" eventName="Next">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Third" to="Done" eventName="Next">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

