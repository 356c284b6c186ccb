# Table of contents. Chapter notebooks are picked up in file order (01_, 02_, ...).
format: jb-book
root: book/intro
parts:
  - caption: Model chapters
    chapters:
      - glob: notebooks/*
  - caption: Site atlas
    chapters:
      - file: book/atlas/index
      - glob: book/atlas/generated/*
  - caption: Audit and reproducibility
    chapters:
      - file: book/audit
      - file: book/reproducibility
      - file: book/api
