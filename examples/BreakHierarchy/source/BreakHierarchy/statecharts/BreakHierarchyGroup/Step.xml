<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Step" uuid="0B0A2AA4-1D0A-4F00-9C26-681B9E94C36E" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Done" event="Success" left="500" top="200" boundingSquareSize="200"/>
		<RemoteState name="LongWait" refuuid="5CC0A17E-0000-4000-8000-000000000001" proxyName="SccUtilityRemoteStateOfferer" left="100" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="LongWait">
		<ParameterMappings>
			<ParameterMapping sourceType="Value" from="" to="durationMs" value='600000'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="LongWait" to="Done" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

