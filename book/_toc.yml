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
      - file: bibliography
