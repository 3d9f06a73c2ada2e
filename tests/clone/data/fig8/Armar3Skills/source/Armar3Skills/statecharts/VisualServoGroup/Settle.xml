<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Settle" uuid="A3000000-0000-4000-8000-000000000022" width="640" height="480" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Settled" event="Success" left="400" top="150" boundingSquareSize="150"/>
		<RemoteState name="Wait" refuuid="5CC0A17E-0000-4000-8000-000000000001" proxyName="SccUtilityRemoteStateOfferer" left="50" top="150" boundingSquareSize="150"/>
	</Substates>
	<Events/>
	<StartState substateName="Wait">
		<ParameterMappings>
			<ParameterMapping sourceType="Value" from="" to="durationMs" value='1'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Wait" to="Settled" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

