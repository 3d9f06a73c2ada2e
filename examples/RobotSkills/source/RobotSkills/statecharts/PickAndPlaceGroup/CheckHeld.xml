<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="CheckHeld" uuid="5C0B0105-0000-4000-8000-000000000105" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="heldObject" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>What the hand unit says it holds</Description>
		</Parameter>
		<Parameter name="object" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The object that should be in the hand</Description>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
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
