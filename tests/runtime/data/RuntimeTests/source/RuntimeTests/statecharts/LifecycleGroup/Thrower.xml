<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Thrower" uuid="A9690DD0-2310-441C-B124-A2B3E40F8932" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="where" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Ok"/>
	</Events>
	<Transitions/>
</State>

