"""The plot of `sdftrace compare`: mesh accuracy, times and image difference against the
grid resolution, from the compare.csv it writes.

    /usr/bin/python3 sdftrace_compare_plot.py compare.csv plot.png

`sdftrace compare` runs it from beside the binary (share/sdftrace/ next to bin/). It
exits with status 3 when matplotlib is missing, so the tool can say why there is no plot.
"""
import csv
import os
import sys


def main(argv):
    if len(argv) != 3:
        sys.stderr.write("usage: %s compare.csv plot.png\n" % argv[0])
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except Exception as e:  # any failure to import means: no plot, and why
        sys.stderr.write("matplotlib unavailable: %s\n" % e)
        return 3
    csv_path, png_path = argv[1:3]
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    n = [int(r["resolution"]) for r in rows]

    def col(key):
        return [float(r[key]) for r in rows]

    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    ax[0].loglog(n, col("max_error"), "o-", label="max |sdf(v)|")
    ax[0].loglog(n, col("rms_error"), "s-", label="RMS |sdf(v)|")
    ax[0].set_xlabel("grid points per axis")
    ax[0].set_ylabel("mesh vertex error (scene units)")
    ax[0].set_title("Mesh accuracy")
    ax[0].legend()
    ax[1].semilogy(n, col("traced_frame_ms"), "o-", label="sphere-traced frame")
    ax[1].semilogy(n, col("mesh_frame_ms"), "s-", label="mesh frame")
    ax[1].semilogy(n, col("meshing_ms"), "^-", label="meshing")
    ax[1].set_xlabel("grid points per axis")
    ax[1].set_ylabel("ms")
    ax[1].set_title("Time")
    ax[1].legend()
    ax[2].plot(n, col("mean_image_difference"), "o-", color="C3", label="image difference")
    ax[2].set_xlabel("grid points per axis")
    ax[2].set_ylabel("mean |traced - mesh| (0..1)")
    ax2 = ax[2].twinx()
    ax2.semilogy(n, col("triangles"), "s--", color="C4", label="triangles")
    ax2.set_ylabel("triangles")
    ax[2].set_title("Traced vs mesh render")
    fig.tight_layout()
    # Written under a temporary name and renamed, as every output of sdftrace.
    tmp = png_path + ".tmp%d.png" % os.getpid()
    fig.savefig(tmp, dpi=90)
    os.replace(tmp, png_path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
