<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="MovePlatform" uuid="5C0B0006-0000-4000-8000-0000000000A6" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="orientationalAccuracy" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>How close the orientation must get (rad)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.05}}' docValue="0.05"/>
		</Parameter>
		<Parameter name="positionalAccuracy" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>How close the position must get (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":10.0}}' docValue="10.0"/>
		</Parameter>
		<Parameter name="timeoutMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Failure when the platform is not there after this long (simulated time on the simulator)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":20000}}' docValue="20000"/>
		</Parameter>
		<Parameter name="x" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Target position of the platform, global frame (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="y" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Target position of the platform, global frame (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="yaw" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Target orientation about the global z axis (rad)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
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

