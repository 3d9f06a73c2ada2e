<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="TypedTop" uuid="F7B401AF-25FC-4B4B-B5EE-450DE3A1B7C1" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters>
		<Parameter name="got" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<LocalState name="Needy" refuuid="C86C2D60-B292-400C-9F1F-7CDBBDC2F55B" left="100" top="200" boundingSquareSize="100"/>
		<RemoteState name="Sender" refuuid="21C8DAD4-123C-47C8-B977-F07D97D11882" proxyName="MappingGroupRemoteStateOfferer" left="250" top="200" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="400" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Sender">
		<ParameterMappings>
			<ParameterMapping sourceType="Value" from="" to="in" value='1'/>
			<ParameterMapping sourceType="Value" from="" to="offset" value='1'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Sender" to="Needy" eventName="Produced">
			<ParameterMappings>
				<ParameterMapping sourceType="Event" from="carried" to="required"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Needy" to="Success" eventName="Ok">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

