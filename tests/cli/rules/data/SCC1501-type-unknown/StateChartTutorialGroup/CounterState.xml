<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="CounterState" uuid="B1CCA92B-FC89-467B-96B7-3378EFD35655" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="counterId" type="::armarx::ChannelRefBase" docType="ChannelRef" optional="no"/>
		<Parameter name="counterMaxValue" type="::armarx::IntegerVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="MaxCountReached"/>
		<Event name="MaxCountNotReached"/>
	</Events>
	<Transitions/>
</State>

