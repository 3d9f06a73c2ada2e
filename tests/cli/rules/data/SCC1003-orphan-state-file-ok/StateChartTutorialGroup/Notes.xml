<?xml version="1.0" encoding="utf-8"?>
<Notes>
	<Note>Waving joints: see the kinematic unit config.</Note>
</Notes>
