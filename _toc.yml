# Table of contents (Jupyter Book 1.x, sphinx-external-toc). Chapters are numbered across parts.
format: jb-book
root: book/intro
parts:
  - caption: Getting started
    chapters:
      - file: book/setup
      - file: book/conventions
  - caption: The problem
    numbered: true
    chapters:
      - file: book/slam_problem
  - caption: Rotations
    numbered: true
    chapters:
      - file: book/vectors
      - file: book/dcm
      - file: book/euler_angles
      - file: book/axis_angle
      - file: book/quaternions
      - file: book/quaternion_rotation
      - file: book/euler_parameters
  - caption: Rigid motion
    numbered: true
    chapters:
      - file: book/transforms
  - caption: Beyond the notes
    numbered: true
    chapters:
      - file: book/lie_so3
      - file: book/lie_se3
      - file: book/quaternion_lie
      - file: book/absolute_orientation
  - caption: Proofs and practice
    numbered: true
    chapters:
      - file: book/proofs
      - file: book/conventions_atlas
      - file: book/eigen_to_numpy
      - file: book/cpp
  - caption: Appendices
    chapters:
      - file: book/ledger
      - file: book/errata
      - file: book/performance
  - caption: Reference
    chapters:
      - file: book/api_map
      - file: book/notation
      - file: book/glossary
      - file: book/references
