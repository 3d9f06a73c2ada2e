<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="SkillTop" uuid="8F1D2C3B-4A5E-4F60-8B7C-9D0E1F2A3B42" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="Skill" refuuid="3E5A0C1B-7D2F-4B8E-9A64-1C0F5D7E2B31" left="100" top="200" boundingSquareSize="100"/>
		<EndState name="Failure" event="Failure" left="250" top="200" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="400" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Skill">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Skill" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Skill" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>
