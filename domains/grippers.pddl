; The robot-arm workshop domain with two-gripper arms, for armplan
; scenarios in which some arm has `grippers = 2`.
;
; Everything about one-gripper arms is domain.pddl (robot-arm-workshop),
; predicate for predicate and action for action: pick-up, put-down, stack
; and unstack keep their names and arguments, so the plan steps of a
; one-gripper arm read as they do in every other scenario. Read that file
; for reach, forbidden zones, sizes, fragility, costs and why a held block
; is not clear. armplan writes problems of this domain only when a scenario
; has a two-gripper arm.
;
; Two grippers. A two-gripper arm has a left and a right gripper on one
; wrist. Each holds one small block, (small ?b) being a static fact of the
; blocks marked `small = true` in the scenario; a block that is not small
; needs the whole hand and is in both grippers at once. A two-gripper arm
; has no (arm-empty ?a) and no (holding ?a ?b): its state is (free-left ?a)
; or (in-left ?a ?b), and (free-right ?a) or (in-right ?a ?b). Its actions
; are those of domain.pddl with the gripper in the name, and the same
; arguments: pick-up-left, put-down-right, stack-both, unstack-left...
;
; Which gripper takes a small block. The left one when it is free, the
; right one only while the left one is busy: pick-up-right and
; unstack-right need (busy-left ?a), kept beside (free-left ?a) because a
; negative precondition on a fluent is outside Fast Downward's fragment. The
; two grippers are interchangeable, so a plan that takes a block into the
; right gripper while the left is free has a mirror image of the same cost
; that takes it into the left one; fixing the choice loses no plan and
; removes the mirror states from the search. The simulation follows the same
; rule, so a plan step's gripper is always the one the simulation uses.
;
; What two grippers buy. Arms do not move in this model (no travel cost;
; domains/travel.pddl has travelling arms, where two grippers save trips),
; so carrying two blocks in one hand costs what carrying them one after the
; other costs: the optimal cost never drops. A second gripper holds a block
; while the arm works with the other one, so a swap or a reorder needs fewer
; put-downs on a spare table, and with a zone or reach restriction that
; forbids the spare table, it makes possible what one gripper cannot do.
;
; With slotted zones too, problems are written for
; domains/grippers-slots.pddl, which is this file with the slots of
; domains/slots.pddl.
;
; Fast Downward fragment: STRIPS with typing, action costs, and negative
; preconditions on the static predicates fragile and small only.

(define (domain robot-arm-workshop-grippers)
  (:requirements :strips :typing :negative-preconditions :action-costs)

  (:types
    arm block location - object)

  (:predicates
    ; --- fluents of one-gripper arms (see domain.pddl) --------------------
    (arm-empty ?a - arm)
    (holding ?a - arm ?b - block)
    ; --- fluents of two-gripper arms --------------------------------------
    ; Exactly one of (free-left ?a) and (in-left ?a ?b) holds, and likewise
    ; on the right; (busy-left ?a) holds exactly when (free-left ?a) does
    ; not. A block that is not small is in-left and in-right at once.
    (free-left ?a - arm)
    (free-right ?a - arm)
    (busy-left ?a - arm)
    (in-left ?a - arm ?b - block)
    (in-right ?a - arm ?b - block)
    ; --- blocks (see domain.pddl) -----------------------------------------
    (on-table ?b - block)
    (on ?b1 - block ?b2 - block)
    (clear ?b - block)
    (at ?b - block ?l - location)

    ; --- static facts -----------------------------------------------------
    (can-reach ?a - arm ?l - location)
    (can-place ?b - block ?l - location)
    (fits-on ?top - block ?bottom - block)
    (fragile ?b - block)
    ; ?b fits in one gripper of a two-gripper arm.
    (small ?b - block))

  (:functions
    (total-cost) - number
    (move-cost ?b - block) - number)

  ; --- one-gripper arms: the actions of domain.pddl ------------------------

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
      (increase (total-cost) (move-cost ?top))))

  ; --- two-gripper arms ----------------------------------------------------

  ; pick-up with the left gripper of ?a.
  (:action pick-up-left
    :parameters (?a - arm ?b - block ?l - location)
    :precondition (and
      (free-left ?a)
      (small ?b)
      (can-reach ?a ?l)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b))
    :effect (and
      (in-left ?a ?b)
      (busy-left ?a)
      (not (free-left ?a))
      (not (on-table ?b))
      (not (at ?b ?l))
      (not (clear ?b))
      (increase (total-cost) (move-cost ?b))))

  ; put-down from the left gripper of ?a.
  (:action put-down-left
    :parameters (?a - arm ?b - block ?l - location)
    :precondition (and
      (in-left ?a ?b)
      (small ?b)
      (can-reach ?a ?l)
      (can-place ?b ?l))
    :effect (and
      (free-left ?a)
      (not (busy-left ?a))
      (not (in-left ?a ?b))
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (increase (total-cost) (move-cost ?b))))

  ; stack from the left gripper of ?a.
  (:action stack-left
    :parameters (?a - arm ?top - block ?bottom - block ?l - location)
    :precondition (and
      (in-left ?a ?top)
      (small ?top)
      (clear ?bottom)
      (at ?bottom ?l)
      (can-reach ?a ?l)
      (can-place ?top ?l)
      (fits-on ?top ?bottom)
      (not (fragile ?bottom)))
    :effect (and
      (free-left ?a)
      (not (busy-left ?a))
      (not (in-left ?a ?top))
      (on ?top ?bottom)
      (at ?top ?l)
      (clear ?top)
      (not (clear ?bottom))
      (increase (total-cost) (move-cost ?top))))

  ; unstack into the left gripper of ?a.
  (:action unstack-left
    :parameters (?a - arm ?top - block ?bottom - block ?l - location)
    :precondition (and
      (free-left ?a)
      (small ?top)
      (can-reach ?a ?l)
      (on ?top ?bottom)
      (at ?top ?l)
      (clear ?top))
    :effect (and
      (in-left ?a ?top)
      (busy-left ?a)
      (not (free-left ?a))
      (clear ?bottom)
      (not (on ?top ?bottom))
      (not (at ?top ?l))
      (not (clear ?top))
      (increase (total-cost) (move-cost ?top))))

  ; pick-up with the right gripper of ?a (the left one is busy).
  (:action pick-up-right
    :parameters (?a - arm ?b - block ?l - location)
    :precondition (and
      (free-right ?a)
      (busy-left ?a)
      (small ?b)
      (can-reach ?a ?l)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b))
    :effect (and
      (in-right ?a ?b)
      (not (free-right ?a))
      (not (on-table ?b))
      (not (at ?b ?l))
      (not (clear ?b))
      (increase (total-cost) (move-cost ?b))))

  ; put-down from the right gripper of ?a (the left one is busy).
  (:action put-down-right
    :parameters (?a - arm ?b - block ?l - location)
    :precondition (and
      (in-right ?a ?b)
      (small ?b)
      (can-reach ?a ?l)
      (can-place ?b ?l))
    :effect (and
      (free-right ?a)
      (not (in-right ?a ?b))
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (increase (total-cost) (move-cost ?b))))

  ; stack from the right gripper of ?a (the left one is busy).
  (:action stack-right
    :parameters (?a - arm ?top - block ?bottom - block ?l - location)
    :precondition (and
      (in-right ?a ?top)
      (small ?top)
      (clear ?bottom)
      (at ?bottom ?l)
      (can-reach ?a ?l)
      (can-place ?top ?l)
      (fits-on ?top ?bottom)
      (not (fragile ?bottom)))
    :effect (and
      (free-right ?a)
      (not (in-right ?a ?top))
      (on ?top ?bottom)
      (at ?top ?l)
      (clear ?top)
      (not (clear ?bottom))
      (increase (total-cost) (move-cost ?top))))

  ; unstack into the right gripper of ?a (the left one is busy).
  (:action unstack-right
    :parameters (?a - arm ?top - block ?bottom - block ?l - location)
    :precondition (and
      (free-right ?a)
      (busy-left ?a)
      (small ?top)
      (can-reach ?a ?l)
      (on ?top ?bottom)
      (at ?top ?l)
      (clear ?top))
    :effect (and
      (in-right ?a ?top)
      (not (free-right ?a))
      (clear ?bottom)
      (not (on ?top ?bottom))
      (not (at ?top ?l))
      (not (clear ?top))
      (increase (total-cost) (move-cost ?top))))

  ; pick-up with both grippers of ?a (?b is not small).
  (:action pick-up-both
    :parameters (?a - arm ?b - block ?l - location)
    :precondition (and
      (free-left ?a)
      (free-right ?a)
      (not (small ?b))
      (can-reach ?a ?l)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b))
    :effect (and
      (in-left ?a ?b)
      (in-right ?a ?b)
      (busy-left ?a)
      (not (free-left ?a))
      (not (free-right ?a))
      (not (on-table ?b))
      (not (at ?b ?l))
      (not (clear ?b))
      (increase (total-cost) (move-cost ?b))))

  ; put-down from both grippers of ?a (?b is not small).
  (:action put-down-both
    :parameters (?a - arm ?b - block ?l - location)
    :precondition (and
      (in-left ?a ?b)
      (in-right ?a ?b)
      (can-reach ?a ?l)
      (can-place ?b ?l))
    :effect (and
      (free-left ?a)
      (free-right ?a)
      (not (busy-left ?a))
      (not (in-left ?a ?b))
      (not (in-right ?a ?b))
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (increase (total-cost) (move-cost ?b))))

  ; stack from both grippers of ?a (?b is not small).
  (:action stack-both
    :parameters (?a - arm ?top - block ?bottom - block ?l - location)
    :precondition (and
      (in-left ?a ?top)
      (in-right ?a ?top)
      (clear ?bottom)
      (at ?bottom ?l)
      (can-reach ?a ?l)
      (can-place ?top ?l)
      (fits-on ?top ?bottom)
      (not (fragile ?bottom)))
    :effect (and
      (free-left ?a)
      (free-right ?a)
      (not (busy-left ?a))
      (not (in-left ?a ?top))
      (not (in-right ?a ?top))
      (on ?top ?bottom)
      (at ?top ?l)
      (clear ?top)
      (not (clear ?bottom))
      (increase (total-cost) (move-cost ?top))))

  ; unstack into both grippers of ?a (?b is not small).
  (:action unstack-both
    :parameters (?a - arm ?top - block ?bottom - block ?l - location)
    :precondition (and
      (free-left ?a)
      (free-right ?a)
      (not (small ?top))
      (can-reach ?a ?l)
      (on ?top ?bottom)
      (at ?top ?l)
      (clear ?top))
    :effect (and
      (in-left ?a ?top)
      (in-right ?a ?top)
      (busy-left ?a)
      (not (free-left ?a))
      (not (free-right ?a))
      (clear ?bottom)
      (not (on ?top ?bottom))
      (not (at ?top ?l))
      (not (clear ?top))
      (increase (total-cost) (move-cost ?top)))))
