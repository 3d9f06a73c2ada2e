<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="LocateObject" uuid="5C0B0004-0000-4000-8000-0000000000A4" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="object" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The object's name</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"cube"}}' docValue="cube"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="position" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>Its centre, global frame, mm</Description>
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

