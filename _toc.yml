# Table of contents (Jupyter Book 1.x, sphinx-external-toc).
format: jb-book
root: book/intro
parts:
  - caption: Getting started
    chapters:
      - file: book/setup
      - file: book/conventions
  - caption: Rotations
    numbered: true
    chapters:
      - file: book/vectors
      - file: book/dcm
      - file: book/axis_angle
      - file: book/quaternions
  - caption: Reference
    chapters:
      - file: book/glossary
