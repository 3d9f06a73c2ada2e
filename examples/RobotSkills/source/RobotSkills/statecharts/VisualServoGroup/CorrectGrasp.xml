<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="CorrectGrasp" uuid="5C0B5E40-0000-4000-8000-000000000003" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="chain" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The kinematic chain whose TCP moves</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RightArm"}}' docValue="RightArm"/>
		</Parameter>
		<Parameter name="clearance" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>How far the grasp pose moves away from the obstacle (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":40.0}}' docValue="40.0"/>
		</Parameter>
		<Parameter name="maxOffset" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Failure when the corrected offset would be farther than this from the object (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":150.0}}' docValue="150.0"/>
		</Parameter>
		<Parameter name="offset" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>The grasp pose relative to the object that collided (global, mm)</Description>
		</Parameter>
		<Parameter name="restForce" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>The sensor's reading before the contact, global frame (N; GuardedServo's output)</Description>
		</Parameter>
		<Parameter name="sensor" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The force/torque sensor of the chain's hand</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"FT R"}}' docValue="FT R"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="contactForce" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>The force the obstacle exerted on the hand (global, N)</Description>
		</Parameter>
		<Parameter name="offset" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>The corrected grasp pose relative to the object (global, mm)</Description>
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

