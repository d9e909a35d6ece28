"""Cal3D file formats: readers for XML and binary files, XML writers, the .cfg file."""
