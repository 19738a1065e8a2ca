"""`make bench`: run every bench_*.py, paper_table.py and mcover_vs_lcover.py here, each printing its own table."""
import glob
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def main() -> int:
    scripts = sorted(glob.glob(os.path.join(HERE, "bench_*.py"))) + [os.path.join(HERE, "paper_table.py"), os.path.join(HERE, "mcover_vs_lcover.py")]
    failed = 0
    for script in scripts:
        print(f"\n## {os.path.basename(script)}\n", flush=True)
        failed += subprocess.call([sys.executable, script]) != 0
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
