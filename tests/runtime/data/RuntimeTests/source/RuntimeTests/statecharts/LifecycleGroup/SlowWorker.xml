<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="SlowWorker" uuid="72F01C1A-D7BE-4C15-963B-69D06DE82D40" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters>
		<Parameter name="result" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Finished"/>
		<Event name="TooSlow"/>
	</Events>
	<Transitions/>
</State>

