<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Watcher" uuid="247D9171-0CE3-440A-BD63-BEC4B56E433F" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="threshold" type="::armarx::FloatVariantData" docType="float" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Triggered"/>
	</Events>
	<Transitions/>
	<Conditions>
		<Condition event="Triggered" expression="Sensor.values.level larger($threshold) || Other.values.alarm equals(true)"/>
	</Conditions>
</State>

