<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="CloseHand" uuid="1C0B8000-0000-4000-8000-000000000002" width="800" height="500" type="Normal State">
	<InputParameters>
		<Parameter name="hand" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The iCub's hand that closes</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RightHand"}}' docValue="RightHand"/>
		</Parameter>
		<Parameter name="requireObject" type="::armarx::BoolVariantData" docType="bool" optional="no">
			<Description>Failure when the hand closes on nothing</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::BoolVariantData","value":true}}' docValue="true"/>
		</Parameter>
		<Parameter name="timeoutMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Failure when the hand has not closed after this long (simulated time)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":5000}}' docValue="5000"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="heldObject" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The object the hand holds, or empty</Description>
		</Parameter>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Close" refuuid="5C0B0003-0000-4000-8000-0000000000A3" proxyName="HandGroupRemoteStateOfferer" left="100" top="200" boundingSquareSize="150"/>
		<EndState name="Failure" event="Failure" left="500" top="300" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="500" top="150" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Success">
			<Description>The hand is closed (on heldObject, if any)</Description>
		</Event>
		<Event name="Failure">
			<Description>It did not close in time, or closed on nothing though requireObject</Description>
		</Event>
	</Events>
	<StartState substateName="Close">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="hand" to="hand"/>
			<ParameterMapping sourceType="Parent" from="requireObject" to="requireObject"/>
			<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Close" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="heldObject" to="heldObject"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Close" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

