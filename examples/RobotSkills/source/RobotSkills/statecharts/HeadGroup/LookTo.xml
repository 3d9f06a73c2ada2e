<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="LookTo" uuid="5C0B0100-0000-4000-8000-000000000100" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="camera" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The camera frame; it looks along its x axis (URDF: x forward, z up)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Camera"}}' docValue="Camera"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"camera"}}' docValue="camera"/>
		</Parameter>
		<Parameter name="panJoint" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The neck joint that turns the gaze left/right (about the camera's z axis)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Neck Yaw"}}' docValue="Neck Yaw"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"neck_yaw"}}' docValue="neck_yaw"/>
		</Parameter>
		<Parameter name="tiltJoint" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The neck joint that turns the gaze up/down (about the camera's y axis)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Neck Pitch"}}' docValue="Neck Pitch"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"neck_pitch"}}' docValue="neck_pitch"/>
		</Parameter>
		<Parameter name="target" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>The point to look at, global frame (mm)</Description>
		</Parameter>
		<Parameter name="timeoutMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Failure when the gaze is not on the target after this long (simulated time on the simulator)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":5000}}' docValue="5000"/>
		</Parameter>
		<Parameter name="tolerance" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Largest angle between the gaze and the direction to the target (rad)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.02}}' docValue="0.02"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="gazeError" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>The angle between the gaze and the direction to the target at the end (rad)</Description>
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
