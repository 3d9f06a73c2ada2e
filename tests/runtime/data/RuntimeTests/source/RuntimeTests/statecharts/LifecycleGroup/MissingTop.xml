<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="MissingTop" uuid="EA66D044-12C5-45AB-9507-F01226D5CB31" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="given" type="::armarx::IntVariantData" docType="int" optional="yes"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="Needy" refuuid="C86C2D60-B292-400C-9F1F-7CDBBDC2F55B" left="100" top="200" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="250" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Needy">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="given" to="required"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Needy" to="Success" eventName="Ok">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

