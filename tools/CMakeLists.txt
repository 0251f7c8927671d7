# Tools (recorder, replay, report) arrive with the DDS layer.
