"""Rewrites a problem of domains/slots.pddl (as `armplan extract` writes it)
into one of slot-objects.pddl: the count objects become N slot objects per
slotted zone, the towers standing on a zone take its first slots, and
(free-slots z countK) becomes (slot-free s) for the remaining K slots.

Usage: python3 to_slot_objects.py < counts.pddl > slot-objects-problem.pddl
"""
import re
import sys

text = sys.stdin.read()
free = dict(re.findall(r"\(free-slots (\S+) count(\d+)\)", text))
bottoms = {}
for block in re.findall(r"\(on-table (\S+)\)", text.split("(:goal")[0]):
    zone = re.search(r"\(at %s (\S+)\)" % re.escape(block), text).group(1)
    bottoms.setdefault(zone, []).append(block)
objects, facts = [], []
for zone, k in free.items():
    towers = bottoms.get(zone, [])
    slots = [f"{zone}-s{i + 1}" for i in range(len(towers) + int(k))]
    objects += slots
    facts += [f"(slot-of {s} {zone})" for s in slots]
    facts += [f"(in-slot {b} {s})" for b, s in zip(towers, slots)]
    facts += [f"(slot-free {s})" for s in slots[len(towers):]]
text = re.sub(r"^; .*\n", "", text)
text = text.replace("robot-arm-workshop-slots", "robot-arm-workshop-slot-objects")
text = re.sub(r"\n\s*count\d+( count\d+)* - count", "\n    " + " ".join(objects) + " - slot", text)
text = re.sub(r"\s*\(free-slots \S+ count\d+\)", "", text)
text = re.sub(r"\s*\(next count\d+ count\d+\)", "", text)
text = text.replace("(:init", "(:init\n    " + "\n    ".join(facts), 1)
sys.stdout.write(text)
