; The robot-arm workshop domain with table slots, for armplan scenarios in
; which some zone has `slots = N`: at most N towers stand on that zone's
; table (a Tower of Hanoi peg is a zone with one slot).
;
; Everything else is domain.pddl (robot-arm-workshop), predicate for
; predicate and action for action; read that file for reach, forbidden
; zones, sizes, fragility, costs and why a held block is not clear. armplan
; writes problems of this domain only when a scenario has a slotted zone
; (and no two-gripper or travelling arm: those go to
; domains/grippers-slots.pddl and domains/travel-slots.pddl), so the
; problems of every other scenario, and their plans, stay those of
; domain.pddl.
;
; Slots. A zone is either unlimited, (unlimited ?l), or has a number of free
; slots, (free-slots ?l ?n), where ?n is one of the count objects count0,
; count1, ... up to the largest number of slots in the problem, ordered by
; the static (next ?n ?n+1). Putting a block down as a new tower takes a
; slot (free-slots goes from ?n to ?n-1), picking up a lone block frees one
; (?n to ?n+1); stack and unstack do not change the number of towers and are
; those of domain.pddl. A zone's capacity is its free slots plus its towers
; in the initial state, so no capacity fact is needed.
;
; Why a count and not slot objects. The other STRIPS encoding gives each
; zone N slot objects, (slot-free ?s), (slot-of ?s ?l) and (in-slot ?b ?s),
; and lets put-down choose a free slot. Its states then also record which
; slot each tower stands in, although the slots of one zone are
; interchangeable: one arrangement appears up to N! times. With a count, a
; state records only how many slots are free, which is all the rules need.
; With one slot per zone (the Tower of Hanoi) both encodings have the same
; states; with more, blind search expands several times as many states on
; slot objects (tests/data/slot_encodings/README.md has the runs and the
; commands that redo them).
;
; Unlimited zones keep pick-up and put-down with the arguments of
; domain.pddl; slotted zones use pick-up-slotted and put-down-slotted, which
; also name the counts before and after. (unlimited ?l) is a positive static
; fact rather than (not (slotted ?l)) for the same reason as can-place: the
; grounder decides it and the task stays small.
;
; Fast Downward fragment: STRIPS with typing, action costs, and one negative
; precondition on a static predicate (fragile).

(define (domain robot-arm-workshop-slots)
  (:requirements :strips :typing :negative-preconditions :action-costs)

  (:types
    arm block location count - object)

  (:predicates
    ; --- fluents (see domain.pddl) ----------------------------------------
    (arm-empty ?a - arm)
    (holding ?a - arm ?b - block)
    (on-table ?b - block)
    (on ?b1 - block ?b2 - block)
    (clear ?b - block)
    (at ?b - block ?l - location)
    ; Zone ?l has ?n free slots (exactly one such fact per slotted zone).
    (free-slots ?l - location ?n - count)

    ; --- static facts -----------------------------------------------------
    (can-reach ?a - arm ?l - location)
    (can-place ?b - block ?l - location)
    (fits-on ?top - block ?bottom - block)
    (fragile ?b - block)
    ; Zone ?l has room for any number of towers.
    (unlimited ?l - location)
    ; ?n2 = ?n1 + 1.
    (next ?n1 - count ?n2 - count))

  (:functions
    (total-cost) - number
    (move-cost ?b - block) - number)

  ; Take ?b from the table of the unlimited zone ?l.
  (:action pick-up
    :parameters (?a - arm ?b - block ?l - location)
    :precondition (and
      (arm-empty ?a)
      (can-reach ?a ?l)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (unlimited ?l))
    :effect (and
      (holding ?a ?b)
      (not (arm-empty ?a))
      (not (on-table ?b))
      (not (at ?b ?l))
      (not (clear ?b))
      (increase (total-cost) (move-cost ?b))))

  ; Put ?b down as a new tower on the unlimited zone ?l.
  (:action put-down
    :parameters (?a - arm ?b - block ?l - location)
    :precondition (and
      (holding ?a ?b)
      (can-reach ?a ?l)
      (can-place ?b ?l)
      (unlimited ?l))
    :effect (and
      (arm-empty ?a)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (not (holding ?a ?b))
      (increase (total-cost) (move-cost ?b))))

  ; Take ?b from the table of the slotted zone ?l: its slot becomes free,
  ; the free slots go from ?before to ?after = ?before + 1.
  (:action pick-up-slotted
    :parameters (?a - arm ?b - block ?l - location ?before - count ?after - count)
    :precondition (and
      (arm-empty ?a)
      (can-reach ?a ?l)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (free-slots ?l ?before)
      (next ?before ?after))
    :effect (and
      (holding ?a ?b)
      (not (arm-empty ?a))
      (not (on-table ?b))
      (not (at ?b ?l))
      (not (clear ?b))
      (free-slots ?l ?after)
      (not (free-slots ?l ?before))
      (increase (total-cost) (move-cost ?b))))

  ; Put ?b down as a new tower on the slotted zone ?l, in a free slot: the
  ; free slots go from ?before to ?after = ?before - 1.
  (:action put-down-slotted
    :parameters (?a - arm ?b - block ?l - location ?before - count ?after - count)
    :precondition (and
      (holding ?a ?b)
      (can-reach ?a ?l)
      (can-place ?b ?l)
      (free-slots ?l ?before)
      (next ?after ?before))
    :effect (and
      (arm-empty ?a)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (not (holding ?a ?b))
      (free-slots ?l ?after)
      (not (free-slots ?l ?before))
      (increase (total-cost) (move-cost ?b))))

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
