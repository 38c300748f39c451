"""Presentation of the knowledge graph: text, file formats, pictures and the interactive page."""
