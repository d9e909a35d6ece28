"""Stage 6: frame sinks (image sequences, GIF, video, raw streams) and subtitles."""
