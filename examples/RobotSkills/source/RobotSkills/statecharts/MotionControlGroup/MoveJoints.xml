<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="MoveJoints" uuid="5C0B0001-0000-4000-8000-0000000000A1" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="durationMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Velocity mode without jointTargets: drive the joints this long, then hold them (simulated time on the simulator)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":0}}' docValue="0"/>
		</Parameter>
		<Parameter name="jointTargets" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="yes">
			<Description>Target angle per joint (rad; mm for prismatic joints); required in Position mode, in Velocity mode where each joint stops</Description>
		</Parameter>
		<Parameter name="jointVelocities" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="yes">
			<Description>Velocity mode: velocity per joint (rad/s; mm/s for prismatic joints)</Description>
		</Parameter>
		<Parameter name="mode" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>Position (drive to jointTargets) or Velocity (drive at jointVelocities until jointTargets or for durationMs)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Position"}}' docValue="Position"/>
		</Parameter>
		<Parameter name="timeoutMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Failure when the joints are not there after this long (simulated time on the simulator)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":10000}}' docValue="10000"/>
		</Parameter>
		<Parameter name="tolerance" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>How close each joint must get (rad or mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.02}}' docValue="0.02"/>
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

