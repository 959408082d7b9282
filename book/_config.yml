# rootstab — jupyter-book 1.0.4.post1 (Sphinx) configuration.
title: "rootstab: stability of linear and linearised systems"
author: "The rootstab authors"
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [_build, vendor, "**.ipynb_checkpoints", "notebooks/.ipynb_checkpoints"]

execute:
  # `make book` reuses a cache of executed notebooks (re-executes only what changed);
  # the test suite builds with execute_notebooks: force (tests/test_book.py).
  execute_notebooks: cache
  cache: ""
  timeout: 600
  allow_errors: false
  stderr_output: show

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - deflist
    - dollarmath
    - substitution
  myst_dmath_double_inline: true

bibtex_bibfiles:
  - references.bib

html:
  use_download_button: true
  use_repository_button: false
  home_page_in_navbar: true
  use_multitoc_numbering: true
  extra_footer: "Built offline: every script of these pages is served by the book itself."

launch_buttons:
  thebe: false
  binderhub_url: ""
  colab_url: ""

repository:
  url: ""

sphinx:
  local_extensions:
    rootstab_ext: _ext
    rootstab_eqnum: _ext
    rootstab_api: _ext
    rootstab_eqindex: _ext
  extra_extensions:
    # exercises and solutions (DEVELOPING.md, "Exercises")
    - sphinx_exercise
    # the API reference (book/api/, book/_ext/rootstab_api.py): autodoc + autosummary +
    # numpydoc (pinned in requirements.txt)
    - sphinx.ext.autodoc
    - sphinx.ext.autosummary
    - numpydoc
  config:
    html_theme: sphinx_book_theme
    # book/_templates/layout.html: the theme's head without the search index on every page
    templates_path: [_templates]
    html_static_path: [vendor]
    # Vendored browser scripts (npm, see package.json) instead of CDNs:
    mathjax_path: mathjax/tex-chtml.js
    # typeset each formula when it comes near the viewport (MathJax's ui/lazy): halves the time
    # to the load event and the DOM of a chapter; every formula still gets its mjx-container
    mathjax3_config:
      loader:
        load: ["ui/lazy"]
    nb_ipywidgets_js:
      require.js: {}
      html-manager/embed-amd.js:
        data-jupyter-widgets-cdn: "_static/html-manager/"
        data-jupyter-widgets-cdn-only: "true"
    nb_execution_raise_on_error: true
    nb_execution_timeout: 600
    nb_render_markdown_format: myst
    nb_merge_streams: true
    numfig: true
    math_numfig: true
    math_eqref_format: "({number})"
    # book/_ext/rootstab_eqnum.py: in these documents every labelled display must carry the
    # paper's number (\tag{16}) or the book's own (\tag{1.A}), with the matching label
    # (DEVELOPING.md, "Equation numbers"). A chapter is added when it is converted.
    rootstab_tagged_chapters:
      - notebooks/01_root_trajectories
      - notebooks/02_manipulator
      - notebooks/03_balancing_robot
      - notebooks/04_three_mass
    numfig_secnum_depth: 1
    bibtex_reference_style: author_year
    bibtex_default_style: plain
    suppress_warnings: ["mystnb.unknown_mime_type"]
    html_theme_options:
      use_download_button: true
      show_toc_level: 2
      navigation_with_keys: false
      search_bar_text: "Search the book…"
      # this dict replaces the one jupyter-book makes from `html:` above (extra_footer,
      # home_page_in_navbar): they are repeated here, or the footer is missing
      extra_footer: "Built offline: every script of these pages is served by the book itself."
      home_page_in_toc: true
      # one search box (the sidebar's): no top bar holding a second one
      navbar_persistent: []
    html_show_sourcelink: false
    # API reference (book/api/): numpydoc renders the sections; class members are documented by
    # autodoc (one entry each), not by numpydoc's autosummary tables; values of module data
    # (long tuples of records) are not printed; signatures without type hints (the
    # Parameters sections give the types).
    numpydoc_show_class_members: false
    numpydoc_class_members_toctree: false
    numpydoc_xref_param_type: false
    autodoc_member_order: bysource
    autodoc_typehints: none
    autodoc_default_options:
      no-value: true
    autosummary_generate: false
    add_module_names: false
    python_maximum_signature_line_length: 60
    # pydata-sphinx-theme's layout reads `default_mode` from the page context; unset, the page
    # starts in mode "" and the theme logs "Got invalid theme mode: . Resetting to auto."
    html_context:
      default_mode: auto
