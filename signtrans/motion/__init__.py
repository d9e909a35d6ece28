"""Stage 3: plan → timeline → poses (sequencer, interpolation, IK, mirroring, subtitles)."""
