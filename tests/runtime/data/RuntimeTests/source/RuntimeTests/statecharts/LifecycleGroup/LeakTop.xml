<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="LeakTop" uuid="FBAE7B6F-6A99-4844-B54C-2F9FCCE35069" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters>
		<Parameter name="leaked" type="::armarx::BoolVariantData" docType="bool" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<EndState name="Success" event="Success" left="100" top="200" boundingSquareSize="100"/>
		<LocalState name="Visit" refuuid="8132E0EB-547E-481E-9975-11D29FDC43E7" left="250" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Visit">
		<ParameterMappings>
			<ParameterMapping sourceType="Value" from="" to="round" value='0'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Visit" to="Visit" eventName="Again">
			<ParameterMappings>
				<ParameterMapping sourceType="Output" from="round" to="round"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Visit" to="Success" eventName="Enough">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="leaked" to="leaked"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>

