# Calls of the mvcs binary. The add-on never links mvcs: every repository action is one
# `mvcs` process, its JSON read where the command has a --json form (docs/json.md).
# A failure (non-zero exit where that means an error, or a binary that cannot be run)
# is a MvcsError carrying mvcs's own message, which operators turn into a Blender report.
import json
import os
import shutil
import subprocess


class MvcsError(Exception):
    pass


def find_binary(configured):
    """The mvcs executable: the preference if set, else `mvcs` on PATH."""
    if configured:
        path = os.path.expanduser(configured)
        if os.path.isfile(path) and os.access(path, os.X_OK):
            return path
        raise MvcsError("mvcs binary not found at '%s' (add-on preferences)" % configured)
    found = shutil.which("mvcs")
    if not found:
        raise MvcsError("mvcs is not on PATH; set its path in the add-on preferences")
    return found


class Result:
    def __init__(self, code, stdout, stderr):
        self.code, self.stdout, self.stderr = code, stdout, stderr

    def json(self):
        try:
            return json.loads(self.stdout)
        except ValueError:
            raise MvcsError("mvcs printed no JSON: %s" % (self.stdout[:200] or self.stderr[:200]))


class Mvcs:
    """One repository (its work tree root) and the binary that works on it."""

    def __init__(self, binary, repo_dir):
        self.binary = binary
        self.repo_dir = repo_dir

    def run(self, *args, ok_codes=(0,), text=True):
        """Runs `mvcs ARGS` in the repository; exit codes outside ok_codes raise MvcsError
        with mvcs's stderr (its first lines), so the caller reports it."""
        if not self.repo_dir or not os.path.isdir(self.repo_dir):
            raise MvcsError("no repository folder: set 'Repository' in the mvcs panel")
        env = dict(os.environ)
        env.setdefault("MVCS_EDITOR", "false")  # never wait on an editor
        try:
            p = subprocess.run([self.binary, *args], cwd=self.repo_dir, capture_output=True,
                               env=env, stdin=subprocess.DEVNULL)
        except OSError as e:
            raise MvcsError("cannot run %s: %s" % (self.binary, e))
        out = p.stdout.decode("utf-8", "replace") if text else p.stdout
        err = p.stderr.decode("utf-8", "replace")
        if p.returncode not in ok_codes:
            msg = err.strip() or (out.strip() if text else "") or "exit status %d" % p.returncode
            msg = msg[len("mvcs: error: "):] if msg.startswith("mvcs: error: ") else msg
            raise MvcsError("mvcs %s: %s" % (args[0], msg))
        return Result(p.returncode, out, err)

    def status(self):
        return self.run("status", "--json").json()

    def log(self, path=None, max_count=None):
        args = ["log", "--json"]
        if max_count:
            args += ["-n", str(max_count)]
        try:
            if path:
                args += ["--", path]
            return self.run(*args).json()
        except MvcsError as e:
            if "no commits" in str(e):
                return []
            raise

    def show_file(self, revision, path):
        """The committed bytes of PATH at REVISION."""
        return self.run("show", "%s:%s" % (revision, path), text=False).stdout

    def diff(self, revision, path):
        """`mvcs diff REV -- PATH --json`: the work-tree file against REV (exit 1 = differs)."""
        return self.run("diff", "--json", revision, "--", path, ok_codes=(0, 1)).json()

    def branches(self):
        out = self.run("branch").stdout
        names, current = [], None
        for line in out.splitlines():
            name = line[2:].strip()
            if not name or name.startswith("("):
                continue
            names.append(name)
            if line.startswith("*"):
                current = name
        return names, current
