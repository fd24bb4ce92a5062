"""``isph export``: an XDMF sidecar that ParaView opens, pointing into the NetCDF-4 file.

The NetCDF-4 file is HDF5, each variable a dataset at the root. The sidecar holds no data: one
Polyvertex grid per output time whose geometry and attributes are HyperSlab selections of column
k of the (trajectory, time) datasets (chunked (n_particles, 1) by isph/output.py, so one time is
one chunk), and the per-particle variables (kind, mass) as whole datasets.
"""

import os
from pathlib import Path
from xml.sax.saxutils import quoteattr

import netCDF4

from isph.scene import SceneError

NUMBER_TYPES = {"f8": ("Float", 8), "f4": ("Float", 4), "i1": ("Char", 1), "u1": ("UChar", 1),
                "i2": ("Int", 2), "i4": ("Int", 4), "i8": ("Int", 8)}
REQUIRED = ("x", "y", "kind", "time")


def open_isph(path):
    """The netCDF4.Dataset of an isph result, or a SceneError naming what is wrong with the file."""
    path = Path(path)
    if not path.is_file():
        raise SceneError(f"{path}: no such file")
    try:
        ds = netCDF4.Dataset(path)
    except OSError:
        raise SceneError(f"{path}: not a NetCDF file") from None
    missing = [v for v in REQUIRED if v not in ds.variables]
    if not str(getattr(ds, "source", "")).startswith("isph") or missing:
        ds.close()
        raise SceneError(f"{path}: not an isph result (no isph 'source' attribute or no "
                         f"{', '.join(missing) or 'particle'} variables)")
    if ds.dimensions["time"].size == 0:
        ds.close()
        raise SceneError(f"{path}: holds no particle fields (no output time was reached)")
    return ds


def write_atomically(path, write):
    """Call write(temporary path) beside ``path``, then rename it to ``path``; on any error remove
    the temporary file, so that no half-written output is left."""
    path = Path(path)
    tmp = path.with_name(f".{path.stem}.partial{path.suffix}")
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def _item(var, source, dims, slab=None):
    kind, precision = NUMBER_TYPES[f"{var.dtype.kind}{var.dtype.itemsize}"]
    data = (f'<DataItem Dimensions="{" ".join(map(str, dims))}" NumberType="{kind}" '
            f'Precision="{precision}" Format="HDF">{source}:/{var.name}</DataItem>')
    if slab is None:
        return data
    k, n = slab
    return (f'<DataItem ItemType="HyperSlab" Dimensions="{n} 1" Type="HyperSlab">'
            f'<DataItem Dimensions="3 2" Format="XML">0 {k} 1 1 {n} 1</DataItem>{data}</DataItem>')


def xdmf(ds, source):
    """The XDMF text for the open dataset ``ds``, whose file is ``source`` relative to the sidecar."""
    n, times = ds.dimensions["trajectory"].size, ds["time"][:]
    fields = [v for v in ds.variables.values() if v.dimensions == ("trajectory", "time")]
    fixed = [v for v in ds.variables.values() if v.dimensions == ("trajectory",) and v.name != "trajectory"]
    dims = (n, len(times))

    def attribute(var, item):
        return f'<Attribute Name={quoteattr(var.name)} AttributeType="Scalar" Center="Node">{item}</Attribute>'

    grids = []
    for k, t in enumerate(times):
        geometry = "".join(_item(ds[c], source, dims, (k, n)) for c in ("x", "y"))
        attrs = [attribute(v, _item(v, source, dims, (k, n))) for v in fields if v.name not in ("x", "y")]
        attrs += [attribute(v, _item(v, source, (n,))) for v in fixed]
        grids.append(f'<Grid Name="t={t:g}" GridType="Uniform"><Time Value="{float(t)!r}"/>'
                     f'<Topology TopologyType="Polyvertex" NumberOfElements="{n}" NodesPerElement="1"/>'
                     f'<Geometry GeometryType="X_Y">{geometry}</Geometry>\n  ' + "\n  ".join(attrs) + "</Grid>")
    return ('<?xml version="1.0" ?>\n<!DOCTYPE Xdmf SYSTEM "Xdmf.dtd" []>\n<Xdmf Version="2.0">\n<Domain>\n'
            f'<Grid Name="particles" GridType="Collection" CollectionType="Temporal">\n'
            + "\n".join(grids) + "\n</Grid>\n</Domain>\n</Xdmf>\n")


def export(path, output=None):
    """Write the sidecar of result ``path`` (default: the same name with .xdmf); returns its path."""
    path = Path(path)
    output = Path(output) if output else path.with_suffix(".xdmf")
    if output.resolve() == path.resolve():
        raise SceneError(f"-o {output}: is the result file itself")
    if not output.parent.is_dir():
        raise SceneError(f"-o {output}: no such directory {output.parent}")
    with open_isph(path) as ds:
        source = os.path.relpath(path.resolve(), output.resolve().parent)
        text = xdmf(ds, source)
    write_atomically(output, lambda tmp: tmp.write_text(text))
    return output
