"""The model format: the document (`document`), the robot platform (`platform`), the names a
model may use (`names`), reading both from files (`loading`) and synthetic models (`synthetic`)."""
