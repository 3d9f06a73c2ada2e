<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="TcpWaypoints" uuid="5C0B0103-0000-4000-8000-000000000103" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="approach" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>Pre-pose relative to the TCP pose (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":0,"y":0,"z":100}}}' docValue="(0, 0, 100)"/>
		</Parameter>
		<Parameter name="offset" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>TCP relative to the centre (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":0,"y":0,"z":0}}}' docValue="(0, 0, 0)"/>
		</Parameter>
		<Parameter name="position" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>The object's centre (mm, global)</Description>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="atX" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>The TCP pose (mm, global)</Description>
		</Parameter>
		<Parameter name="atY" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>The TCP pose (mm, global)</Description>
		</Parameter>
		<Parameter name="atZ" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>The TCP pose (mm, global)</Description>
		</Parameter>
		<Parameter name="preX" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>The pre-pose (mm, global)</Description>
		</Parameter>
		<Parameter name="preY" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>The pre-pose (mm, global)</Description>
		</Parameter>
		<Parameter name="preZ" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>The pre-pose (mm, global)</Description>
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
