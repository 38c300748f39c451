"""Language: semantic analysis, canonical concepts, context extraction and the dialogue."""
