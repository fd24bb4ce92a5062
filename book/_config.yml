title: "isph: solitary waves over rigid and porous beds"
author: the isph developers
only_build_toc_files: true
execute:
  execute_notebooks: force     # the NetCDF files change under the pages: never trust a cache
  allow_errors: false          # a page that raises (a NaN, a missing file) fails the build
  timeout: 900
  stderr_output: remove
sphinx:
  config:
    html_show_copyright: false
parse:
  myst_enable_extensions: [dollarmath, amsmath]
