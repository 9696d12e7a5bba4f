# A passenger avatar walks into the lounge and stands in the path of group A; the crowd walks
# around it. Run: velos-client --domain D --name passenger --role passenger --script passenger.yaml
- wait until: running
- do: go to -1.0 2.2
- wait until: finished
- expect: rejected == 0
