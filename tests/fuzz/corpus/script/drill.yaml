# A drill: the alarm at once, a door closed at 12.5 s, a rougher sea at 20 s, everyone out by 300 s.
- do: sound alarm
- at: 12.5
  do: close door D3
- at: 20
  do: sea state hs 3.5 tp 9
- wait: 1.5
- wait until: all arrived or time > 300
- expect: arrived >= 18
- expect: mii > 0 and not paused
- do: leave
