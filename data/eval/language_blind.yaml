# Blind part of the language evaluation set (same format as language.yaml): written last and run
# once, never tuned on. Its numbers are the estimate of how the analyser does on new talk.
sections:
  # Placeholder: the old blind items were seen while tuning (issue 9) and moved to
  # language_heldout.yaml; a fresh blind set, written by someone who never saw the code, goes here.
  - name: placeholder (blind)
    category: 1
    items: []
