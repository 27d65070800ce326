; The robot-arm workshop domain of armplan.
;
; Several arms move blocks between zones (tables) and stack them. The domain
; extends the assignment's "blocks-world" sample so that the constraints of a
; real workshop are part of the model, not only of the simulator:
;   - reach: an arm only works in the zones it can reach;
;   - forbidden zones: some blocks may not be put in some zones;
;   - sizes: a block only goes on a block at least as large;
;   - fragile blocks support nothing;
;   - action costs: every action costs the move cost of the block it handles.
; The simulation (src/world.rs) checks exactly these preconditions, in this
; order, so that a plan valid here is executable there and vice versa.
;
; Fast Downward fragment: STRIPS with typing, action costs, and one negative
; precondition on a static predicate (fragile), which the translator compiles
; away. No disjunction, no conditional effects, no quantifiers.

(define (domain robot-arm-workshop)
  (:requirements :strips :typing :negative-preconditions :action-costs)

  (:types
    arm block location - object)

  (:predicates
    ; --- fluents -------------------------------------------------------
    ; The gripper of ?a is empty. Exactly one of (arm-empty ?a) and
    ; (holding ?a ?b) holds for each arm: a gripper holds at most one block.
    (arm-empty ?a - arm)
    (holding ?a - arm ?b - block)
    ; ?b is the bottom block of a tower standing on a table.
    (on-table ?b - block)
    (on ?b1 - block ?b2 - block)
    ; Nothing is on ?b and no gripper holds ?b. A held block is NOT clear:
    ; that is what stops a second arm from stacking onto a block that the
    ; first arm is carrying (the assignment's sample domain forgets to delete
    ; (clear ?b) in pick-up and allows exactly that).
    (clear ?b - block)
    ; ?b is in zone ?l. Every block of a tower carries the zone of the tower,
    ; not only the bottom one: stack and unstack can then check the arm's
    ; reach and the zone's restrictions without recursion, and a goal can say
    ; "this tower stands on table3". A held block is in no zone.
    (at ?b - block ?l - location)

    ; --- static facts (never changed by an action) -----------------------
    ; Arm ?a can reach zone ?l.
    (can-reach ?a - arm ?l - location)
    ; Block ?b may be in zone ?l (on the table or anywhere in a tower).
    ; Forbidden zones are the pairs for which this fact is absent.
    (can-place ?b - block ?l - location)
    ; ?top may be stacked on ?bottom: size(?top) <= size(?bottom). The
    ; generator writes the relation out pair by pair (sizes are not
    ; expressible without numeric fluents, which Fast Downward refuses in
    ; preconditions); the importer recovers sizes as ranks of this order.
    (fits-on ?top - block ?bottom - block)
    ; Nothing may be put on ?b; it must stay on top of its tower.
    (fragile ?b - block))

  (:functions
    (total-cost) - number
    ; The cost of every action that handles ?b (heavy or delicate blocks
    ; cost more to move). With unit move costs, plan cost = plan length.
    (move-cost ?b - block) - number)

  ; Take ?b from the table in zone ?l. ?b must be the whole tower (clear).
  (:action pick-up
    :parameters (?a - arm ?b - block ?l - location)
    :precondition (and
      (arm-empty ?a)
      (can-reach ?a ?l)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b))
    :effect (and
      (holding ?a ?b)
      (not (arm-empty ?a))
      (not (on-table ?b))
      (not (at ?b ?l))
      ; A held block is not clear (see the predicate's comment).
      (not (clear ?b))
      (increase (total-cost) (move-cost ?b))))

  ; Put the held block ?b on the table in zone ?l, as a new tower. Zones
  ; have room for any number of towers.
  (:action put-down
    :parameters (?a - arm ?b - block ?l - location)
    :precondition (and
      (holding ?a ?b)
      (can-reach ?a ?l)
      (can-place ?b ?l))
    :effect (and
      (arm-empty ?a)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (not (holding ?a ?b))
      (increase (total-cost) (move-cost ?b))))

  ; Put the held block ?top on ?bottom, the top of a tower in zone ?l.
  ; ?l is a parameter (bound by (at ?bottom ?l)) so that reach and
  ; forbidden zones are checked for the zone the tower stands in.
  (:action stack
    :parameters (?a - arm ?top - block ?bottom - block ?l - location)
    :precondition (and
      (holding ?a ?top)
      (clear ?bottom)
      (at ?bottom ?l)
      (can-reach ?a ?l)
      (can-place ?top ?l)
      (fits-on ?top ?bottom)
      (not (fragile ?bottom)))
    :effect (and
      (arm-empty ?a)
      (on ?top ?bottom)
      (at ?top ?l)
      (clear ?top)
      (not (holding ?a ?top))
      (not (clear ?bottom))
      (increase (total-cost) (move-cost ?top))))

  ; Take ?top, the top block of a tower in zone ?l, off ?bottom.
  (:action unstack
    :parameters (?a - arm ?top - block ?bottom - block ?l - location)
    :precondition (and
      (arm-empty ?a)
      (can-reach ?a ?l)
      (on ?top ?bottom)
      (at ?top ?l)
      (clear ?top))
    :effect (and
      (holding ?a ?top)
      (clear ?bottom)
      (not (arm-empty ?a))
      (not (on ?top ?bottom))
      (not (at ?top ?l))
      (not (clear ?top))
      (increase (total-cost) (move-cost ?top)))))
