<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Pushed" uuid="5CC0F022-0000-4000-8000-00000000B001" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="After" refuuid="5CC0F022-0000-4000-8000-00000000B003" left="300" top="120" boundingSquareSize="150"/>
		<EndState name="Done" event="Success" left="560" top="120" boundingSquareSize="150"/>
		<EndState name="Missed" event="Failure" left="300" top="400" boundingSquareSize="150"/>
		<LocalState name="Watch" refuuid="5CC0F022-0000-4000-8000-00000000B002" left="40" top="120" boundingSquareSize="150"/>
	</Substates>
	<Events>
		<Event name="Success"/>
		<Event name="Failure"/>
	</Events>
	<StartState substateName="Watch">
		<ParameterMappings>
			<ParameterMapping sourceType="Value" from="" to="sideways" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-15.0}}'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Watch" to="After" eventName="Moved">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Watch" to="Missed" eventName="TooLate">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="After" to="Done" eventName="Next">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

