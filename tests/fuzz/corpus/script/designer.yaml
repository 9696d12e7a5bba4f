# The designer starts the session when everyone is in, pauses it for a look at 2 s, resumes, and
# follows it to the end. Run: velos-client --domain D --name designer --role designer --script designer.yaml
- wait until: participants >= 4
- do: resume                 # starts a session that waits for its start (velos-server --wait-start)
- at: 2.0
  do: pause
- wait: 0.5                  # wall-clock seconds
- expect: paused
- do: resume
- wait until: finished
- expect: rejected == 0
