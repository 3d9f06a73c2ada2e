<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="TimedWait" uuid="1CE00000-0000-4000-8000-0000000000D5" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="durationMs" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="enteredAt" type="::armarx::DoubleVariantData" docType="double" optional="no"/>
		<Parameter name="leftAt" type="::armarx::DoubleVariantData" docType="double" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Elapsed"/>
	</Events>
	<Transitions/>
</State>
