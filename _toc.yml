# Table of contents. Pages are picked up by file name within each part, so adding a chapter
# means adding a file (notebooks/NN_topic.py); a new part needs its glob here (an empty glob
# is a build warning).
format: jb-book
root: book/intro
parts:
  - caption: The concept
    chapters:
      - glob: book/concept/*
  - caption: Model chapters
    chapters:
      - glob: notebooks/0*
      - glob: notebooks/1[01]_*
  - caption: Higher-fidelity verification
    chapters:
      - glob: notebooks/1[2-9]_*
  - caption: Results and discussion
    chapters:
      - glob: book/discussion/*
  - caption: Site atlas
    chapters:
      - file: book/atlas/index
      - glob: book/atlas/generated/*
  - caption: Audit and reproducibility
    chapters:
      - file: book/audit
      - file: book/reproducibility
      - file: book/api
