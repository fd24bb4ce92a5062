title: "isph: solitary waves over rigid and porous beds"
author: the isph developers
only_build_toc_files: true
execute:
  execute_notebooks: force     # the NetCDF files change under the pages: never trust a cache
  allow_errors: false          # a page that raises (a NaN, a missing file) fails the build
  timeout: 900
  stderr_output: remove
html:
  favicon: favicon.svg         # else the browser asks for /favicon.ico and gets a 404
sphinx:
  local_extensions:
    book_assets: _ext          # MathJax from the book's own _static, not a CDN; scripts once
  config:
    html_show_copyright: false
    mathjax_path: mathjax/tex-mml-chtml.js
    html_context:
      default_mode: light      # unset, the theme logs "Got invalid theme mode" on a first visit
parse:
  myst_enable_extensions: [dollarmath, amsmath]
