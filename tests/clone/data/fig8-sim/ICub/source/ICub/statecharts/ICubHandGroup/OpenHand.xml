<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="OpenHand" uuid="1C0B8000-0000-4000-8000-000000000001" width="800" height="500" type="Normal State">
	<InputParameters>
		<Parameter name="hand" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The iCub's hand that opens</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RightHand"}}' docValue="RightHand"/>
		</Parameter>
		<Parameter name="timeoutMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Failure when the hand is not open after this long (simulated time)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":5000}}' docValue="5000"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Failure" event="Failure" left="500" top="300" boundingSquareSize="100"/>
		<RemoteState name="Open" refuuid="5C0B0002-0000-4000-8000-0000000000A2" proxyName="HandGroupRemoteStateOfferer" left="100" top="200" boundingSquareSize="150"/>
		<EndState name="Success" event="Success" left="500" top="150" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Success">
			<Description>The hand is open</Description>
		</Event>
		<Event name="Failure">
			<Description>It did not open in time</Description>
		</Event>
	</Events>
	<StartState substateName="Open">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="hand" to="hand"/>
			<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Open" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Open" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

