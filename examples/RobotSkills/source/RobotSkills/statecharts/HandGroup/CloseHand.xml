<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="CloseHand" uuid="5C0B0003-0000-4000-8000-0000000000A3" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="hand" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The hand, as named in the robot's side file</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Gripper"}}' docValue="Gripper"/>
		</Parameter>
		<Parameter name="requireObject" type="::armarx::BoolVariantData" docType="bool" optional="no">
			<Description>Failure when the hand closes on nothing</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::BoolVariantData","value":false}}' docValue="false"/>
		</Parameter>
		<Parameter name="timeoutMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Failure when the hand has not closed after this long (simulated time on the simulator)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":5000}}' docValue="5000"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="heldObject" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The object the hand holds, or empty</Description>
		</Parameter>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Success">
			<Description>The skill did what it was asked</Description>
		</Event>
		<Event name="Failure">
			<Description>It could not (the event's reason says why)</Description>
		</Event>
	</Events>
	<Transitions/>
</State>

