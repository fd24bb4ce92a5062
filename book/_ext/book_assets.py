"""What the pages load, fixed for a reader without a network and a console without errors:
MathJax served from the book itself (the copy the django-static-mathjax package installs, not a
CDN), and each script added once (sphinx-thebe's inline set-up is registered twice under
Jupyter Book 1, and the second `const THEBE_JS_URL` is a SyntaxError in the browser)."""

import shutil
from importlib.resources import files
from pathlib import Path

MATHJAX = ("tex-mml-chtml.js", "output/chtml/fonts/woff-v2")  # the script, and the fonts it loads


def copy_mathjax(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    source = Path(str(files("mathjax"))) / "static" / "mathjax" / "es5"
    target = Path(app.outdir) / "_static" / "mathjax"
    for part in MATHJAX:
        if (source / part).is_dir():
            shutil.copytree(source / part, target / part, dirs_exist_ok=True)
        else:
            (target / part).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source / part, target / part)


def scripts_once(app, pagename, templatename, context, doctree):
    seen, unique = set(), []
    for script in context.get("script_files", []):
        name = getattr(script, "filename", script) or ""  # an inline script is None or "", by who added it
        key = (str(name), repr(sorted(getattr(script, "attributes", {}).items())))
        if key not in seen:
            seen.add(key)
            unique.append(script)
    context["script_files"] = unique


def setup(app):
    app.connect("build-finished", copy_mathjax)
    app.connect("html-page-context", scripts_once, priority=900)  # after the others have added theirs
    return {"parallel_read_safe": True}
