#!/usr/bin/env python3
"""concord_teleop driven through a pseudo-terminal, as a user at a keyboard would: w w w (forward
0.3 m/s), a (lateral 0.1 m/s), space (stop), x (quit). lcm-logger records MOTION_COMMAND on a
private LCM port; the log must hold those commands in that order, sent at the tool's rate between
key presses (the dead-man's heartbeat), each with the dead-man timeout and the run id given, the
last one a stop.
Usage: test_teleop.py BUILD_DIR"""
import os, pty, select, signal, subprocess, sys, tempfile, time

build = sys.argv[1]
url = "udpm://239.255.76.67:7723?ttl=0"
failures = []


def check(what, ok):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


tmp = tempfile.mkdtemp(prefix="concord_test_teleop.")
log = os.path.join(tmp, "lcm.log")
logger = subprocess.Popen(["lcm-logger", "--lcm-url=" + url, log], stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL)
time.sleep(0.5)
pid, fd = pty.fork()
if pid == 0:
    os.execv(os.path.join(build, "tools/concord_teleop"),
             ["concord_teleop", "--lcm-url", url, "--rate", "20", "--deadman", "0.5",
              "--run-id", "4242"])
output = b""


def read_for(seconds):
    global output
    end = time.time() + seconds
    while time.time() < end:
        r, _, _ = select.select([fd], [], [], 0.05)
        if r:
            try:
                output += os.read(fd, 4096)
            except OSError:
                return


read_for(1.0)
for key in ["w", "w", "w", "a", " ", "x"]:
    os.write(fd, key.encode())
    read_for(0.4)
read_for(1.0)
_, status = os.waitpid(pid, 0)
time.sleep(0.5)
logger.send_signal(signal.SIGINT)
logger.wait(timeout=10)
text = output.decode(errors="replace")
check("concord_teleop exits 0 on x (status %d)" % status, os.WEXITSTATUS(status) == 0)
check("it shows the command as keys change it", "forward 0.30 m/s, lateral 0.10 m/s" in text)
lines = subprocess.run([os.path.join(build, "test/integration/integration_log_probe"), log,
                        "motion-commands"], capture_output=True, text=True).stdout.split("\n")
commands = [l.split() for l in lines if l.strip()]
check("the log has MOTION_COMMAND messages (%d)" % len(commands), len(commands) > 0)
seen = [(float(c[0]), float(c[1]), int(c[4])) for c in commands]
order = []
for s in seen:
    if not order or order[-1] != s:
        order.append(s)
expected = [(0.1, 0.0, 0), (0.2, 0.0, 0), (0.3, 0.0, 0), (0.3, 0.1, 0), (0.0, 0.0, 1)]
check("the commands in the order of the keys: %s" % order,
      [o for o in order if o != (0.0, 0.0, 0)] == expected)
# About 2.6 s between the first key and the end at 20 Hz: the heartbeat repeats the command.
check("sent at the rate between keys (%d messages)" % len(commands), len(commands) >= 30)
check("every command carries the dead-man timeout 0.5 s and source teleop",
      all(c[5] == "0.500" and c[6] == "teleop" for c in commands))
check("the last command is a stop", bool(commands) and commands[-1][4] == "1")
check("every command carries the run id given (--run-id 4242)",
      all(len(c) > 7 and c[7] == "4242" for c in commands))
if failures:
    print("test_teleop: %d check(s) failed; the log is in %s" % (len(failures), tmp))
    sys.exit(1)
subprocess.run(["rm", "-rf", tmp])
print("test_teleop: all checks passed")
