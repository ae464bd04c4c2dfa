# Jupyter Book 1.x configuration (Sphinx). Build: `make book`.
title: "Rigid motion for visual SLAM"
author: "The rigidmotion authors"
copyright: "2026"
logo: ""
only_build_toc_files: true
bibtex_bibfiles:
  - book/references.bib
exclude_patterns: [_build, ".*", "**/.*", "**.ipynb_checkpoints", README.md, benchmarks, tests, src, tools]

# The notebooks are executed by the test suite (nbval) against their stored outputs;
# the book renders those stored outputs, so what a reader sees is what was tested.
execute:
  execute_notebooks: "off"

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  home_page_in_navbar: true

latex:
  latex_documents:
    targetname: rigidmotion.tex

sphinx:
  # tools/book_assets.py: MathJax served from the build itself (_static/mathjax), never from a
  # CDN, only the components the pages load; no source maps.
  local_extensions:
    book_assets: tools
  config:
    html_context:
      # Left empty, the theme's mode is reported as an error in the console of every page.
      # Light: the figures are drawn on white.
      default_mode: light
    # Jupyter Book's default extensions less sphinx_thebe (the book has no live code cells; it
    # declared its THEBE_JS_URL constant twice on every page, an error in every console), plus
    # the book's own.
    extensions:
      - sphinx_togglebutton
      - sphinx_copybutton
      - myst_nb
      - jupyter_book
      - sphinx_comments
      - sphinx_external_toc
      - sphinx.ext.intersphinx
      - sphinx_design
      - sphinx_book_theme
      - sphinx_proof
      - sphinxcontrib.bibtex
      - book_assets
    nitpicky: true
    html_static_path: ["book/_static"]
    html_css_files: ["rigidmotion.css"]
    bibtex_reference_style: author_year
    nb_render_markdown_format: myst
    numfig: true
    math_numfig: true
    math_eqref_format: "({number})"
    html_show_copyright: false
    html_last_updated_fmt: ""
    suppress_warnings: []
    mathjax3_config:
      # The components tools/book_assets.py ships (MATHJAX_LOADER there): TeX in, CommonHTML
      # out, hidden MathML for screen readers; no menu.
      loader:
        load: ["input/tex", "output/chtml", "a11y/assistive-mml"]
      tex:
        # An undefined macro is an error (shown as mjx-merror), not silently red text.
        packages: {"[-]": ["noundefined"]}
        macros:
          bm: ["\\boldsymbol{#1}", 1]
