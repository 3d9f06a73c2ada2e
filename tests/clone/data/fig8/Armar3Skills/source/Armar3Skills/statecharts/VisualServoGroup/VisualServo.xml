<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="VisualServo" uuid="A3000000-0000-4000-8000-000000000021" width="900" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="steps" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="reached" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Approach" refuuid="A3000000-0000-4000-8000-000000000011" proxyName="MotionControlGroupRemoteStateOfferer" left="80" top="220" boundingSquareSize="180"/>
		<EndState name="Reached" event="Success" left="700" top="220" boundingSquareSize="160"/>
		<LocalState name="Settle" refuuid="A3000000-0000-4000-8000-000000000022" left="400" top="220" boundingSquareSize="180"/>
	</Substates>
	<Events/>
	<StartState substateName="Approach">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="steps" to="steps"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Approach" to="Settle" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="reached" to="reached"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Settle" to="Reached" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

