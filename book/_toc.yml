# Only pages that exist. Chapters are added as their notebooks land.
format: jb-book
root: intro
parts:
  - caption: Front matter
    chapters:
      - file: notation
  - caption: Chapters
    numbered: true
    chapters:
      - file: notebooks/01_root_trajectories
      - file: notebooks/02_manipulator
      - file: notebooks/03_balancing_robot
      - file: notebooks/04_three_mass
      - file: notebooks/05_your_own_system
  - caption: Appendices
    numbered: false
    chapters:
      - file: errata
      - file: api/reference
        sections:
          - file: api/poly
          - file: api/rootlocus
          - file: api/regions
          - file: api/placement
          - file: api/abscissa
          - file: api/validation
          - file: api/models_bendrikov1971
          - file: api/models_manipulator
          - file: api/models_balancing_robot
          - file: api/models_three_mass
          - file: api/papers
          - file: api/checks
          - file: api/viz
          - file: api/chapters
      - file: equation_index
      - file: glossary
      - file: bibliography
