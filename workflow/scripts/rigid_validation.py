"""Write the rigid-bed validation figures (celerity, crest-height error, profile RMS) as JSON."""

import json

from isph.analysis import open_result, rigid_validation


def main(nc, out):
    with open(out, "w") as f:
        json.dump(rigid_validation(open_result(nc)), f, indent=1)


main(snakemake.input[0], snakemake.output[0])  # noqa: F821
