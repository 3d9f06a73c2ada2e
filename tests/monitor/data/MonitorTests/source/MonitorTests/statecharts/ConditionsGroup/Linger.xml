<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Linger" uuid="5CC0F022-0000-4000-8000-00000000B003" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Next">
			<Description>Raised by the timeout: the parent goes on</Description>
		</Event>
	</Events>
	<Transitions/>
	<Timeout event="Next" ms="1500"/>
</State>

