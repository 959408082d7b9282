# Only pages that exist. Chapters are added as their notebooks land.
format: jb-book
root: intro
parts:
  - caption: Front matter
    chapters:
      - file: notation
  - caption: Appendices
    numbered: false
    chapters:
      - file: errata
      - file: bibliography
