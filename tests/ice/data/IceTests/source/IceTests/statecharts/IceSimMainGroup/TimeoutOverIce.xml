<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="TimeoutOverIce" uuid="1CE00000-0000-4000-8000-0000000000D6" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="durationMs" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="enteredAt" type="::armarx::DoubleVariantData" docType="double" optional="no"/>
		<Parameter name="leftAt" type="::armarx::DoubleVariantData" docType="double" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Wait" refuuid="1CE00000-0000-4000-8000-0000000000D5" proxyName="IceSimHandGroupRemoteStateOfferer" left="100" top="200" boundingSquareSize="200"/>
		<EndState name="Success" event="Success" left="500" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Wait">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="durationMs" to="durationMs"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Wait" to="Success" eventName="Elapsed">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="enteredAt" to="enteredAt"/>
				<ParameterMapping sourceType="Output" from="leftAt" to="leftAt"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>
