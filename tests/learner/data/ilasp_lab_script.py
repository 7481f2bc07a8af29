"""A lab's script written for ILASP 4, kept as such: it runs ``ILASP`` by name on each task given and
prints one JSON object per task (the hypothesis lines ILASP prints, or null when UNSATISFIABLE).

The drop-in test runs it unchanged with the workbench's ``ILASP`` on PATH.
"""

import json
import subprocess
import sys


def learn(task: str) -> list[str] | None:
    output = subprocess.run(["ILASP", "--version=4", task], capture_output=True, text=True, check=True).stdout
    if output.strip().endswith("UNSATISFIABLE"):
        return None
    final = output.split("%% Final Hypothesis:", 1)[1]
    return [line for line in final.splitlines() if line.strip() and not line.startswith("%%")]


if __name__ == "__main__":
    for path in sys.argv[1:]:
        print(json.dumps({"task": path, "hypothesis": learn(path)}))
