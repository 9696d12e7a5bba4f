# The crew member opens the closed door D3 at 5 s, so that group A can leave the port corridor,
# and expects everyone in the lounge. Run: velos-client --domain D --name crew --role crew --script crew.yaml
- at: 5.0
  do: open door D3
- wait until: all arrived or finished
- expect: arrived == 16 and rejected == 0
