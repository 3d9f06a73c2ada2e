<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="ZeroForce" uuid="5C0B0009-0000-4000-8000-0000000000A9" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="chain" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The kinematic chain whose TCP yields</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RightArm"}}' docValue="RightArm"/>
		</Parameter>
		<Parameter name="sensor" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The force/torque sensor of the side file on that chain</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"FT R"}}' docValue="FT R"/>
		</Parameter>
		<Parameter name="threshold" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>External force: the reading minus the tare, taken 200 ms after entry; Success once it has stayed below this for holdMs (N)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":1.0}}' docValue="1.0"/>
		</Parameter>
		<Parameter name="gain" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>TCP velocity per N of external force (mm/s per N)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":20.0}}' docValue="20.0"/>
		</Parameter>
		<Parameter name="holdMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>How long the external force must stay below the threshold (ms)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":300}}' docValue="300"/>
		</Parameter>
		<Parameter name="timeoutMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Failure when it has not held still after this long (simulated time on the simulator)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":5000}}' docValue="5000"/>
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
