; The robot-arm workshop domain with travelling arms, for armplan
; scenarios with `travel = true` (for the workspace or for some arm).
;
; Everything else is domains/grippers.pddl, predicate for predicate and
; action for action, which is domain.pddl plus two-gripper arms: read
; those files for reach, forbidden zones, sizes, fragility, costs, why a
; held block is not clear, and the grippers. Every block action has one
; more precondition, (over ?a ?l): an arm works only in the zone it is
; over. armplan writes problems of this domain only when some arm travels;
; plans of one-gripper arms keep the four actions and their arguments, and
; plans of two-gripper arms the gripper actions, so the only new steps are
; the moves.
;
; Travel. A travelling arm hangs over one zone at a time, (over ?a ?l),
; and moves one zone at a time, to a zone next to it, (adjacent ?l1 ?l2),
; which is the zones' order in the scenario file, both ways. A move
; stays inside the arm's reach (a travelling arm's reach is a run of
; adjacent zones, checked when the workspace is built) and costs the
; arm's (hop-cost ?a), so a plan's cost counts the distance its arms
; travel, hop by hop, and its time does too (one hop, one time step).
; The planner then chooses the nearer arm for a job, and a two-gripper arm
; carries two small blocks in one trip.
;
; Why hop by hop rather than one action per trip (move ?a ?from ?to with
; a distance cost): one hop per action keeps the state small (an arm has
; one position fact), makes cost and time proportional to the distance,
; and makes shared rails expressible in STRIPS: an arm on a rail may only
; enter a zone that no other arm of the rail is over, (vacant ?r ?l),
; and since every move goes to a neighbouring zone, two arms of one rail
; can never pass each other: no plan needs them to, and the schedule,
; which keeps the plan's partial order, keeps them in order too. A trip
; action would have to check every zone in between, which needs one
; action per distance or quantified conditions outside the fragment.
;
; Arms that do not travel. A workspace may mix travelling arms with arms
; that do not travel (`travel` per arm). Such an arm is over every zone
; of its reach from the start, and no move applies to it: move needs
; (own-track ?a) and move-on-rail needs (on-rail ?a ?r), static facts of
; travelling arms only. So it works in its reach without moving, for free,
; as in domain.pddl. The arms of one rail either all travel or none does
; (a rail of arms that do not travel is a scheduling constraint, see
; ARCHITECTURE.md).
;
; Two actions, not one, because an arm on its own track has no rail
; object to keep vacant: move for arms on their own track and
; move-on-rail for arms on a shared rail, whose extra argument is the
; rail the arm hangs on.
;
; With slotted zones too, problems are written for
; domains/travel-slots.pddl, which is this file with the slots of
; domains/slots.pddl.
;
; Fast Downward fragment: STRIPS with typing, action costs, and negative
; preconditions on the static predicates fragile and small only.

(define (domain robot-arm-workshop-travel)
  (:requirements :strips :typing :negative-preconditions :action-costs)

  (:types
    arm block location rail - object)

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
    (small ?b - block)
    ; --- travel ------------------------------------------------------------
    ; Fluent: ?a is over zone ?l. A travelling arm is over exactly one
    ; zone; an arm that does not travel is over every zone of its reach,
    ; and no action changes that.
    (over ?a - arm ?l - location)
    ; Fluent: no arm of the travelling rail ?r is over ?l.
    (vacant ?r - rail ?l - location)
    ; Static: ?l1 and ?l2 are next to each other (both ways), in the zones'
    ; order in the scenario file.
    (adjacent ?l1 - location ?l2 - location)
    ; Static: ?a travels on a track of its own.
    (own-track ?a - arm)
    ; Static: ?a travels on the shared rail ?r.
    (on-rail ?a - arm ?r - rail))

  (:functions
    (total-cost) - number
    (move-cost ?b - block) - number
    ; What one hop of the travelling arm ?a costs.
    (hop-cost ?a - arm) - number)

  ; --- one-gripper arms: the actions of domain.pddl ------------------------

  ; Take ?b from the table in zone ?l. ?b must be the whole tower (clear).
  (:action pick-up
    :parameters (?a - arm ?b - block ?l - location)
    :precondition (and
      (arm-empty ?a)
      (can-reach ?a ?l)
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (over ?a ?l)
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
      (increase (total-cost) (move-cost ?top))))

  ; --- travel -------------------------------------------------------------

  ; The travelling arm ?a, on a track of its own, goes one zone along it,
  ; from over ?from to over ?to, inside its reach.
  (:action move
    :parameters (?a - arm ?from - location ?to - location)
    :precondition (and
      (own-track ?a)
      (over ?a ?from)
      (adjacent ?from ?to)
      (can-reach ?a ?to))
    :effect (and
      (over ?a ?to)
      (not (over ?a ?from))
      (increase (total-cost) (hop-cost ?a))))

  ; The travelling arm ?a on the shared rail ?r goes one zone along it,
  ; into a zone no other arm of the rail is over.
  (:action move-on-rail
    :parameters (?a - arm ?r - rail ?from - location ?to - location)
    :precondition (and
      (on-rail ?a ?r)
      (over ?a ?from)
      (adjacent ?from ?to)
      (can-reach ?a ?to)
      (vacant ?r ?to))
    :effect (and
      (over ?a ?to)
      (not (over ?a ?from))
      (vacant ?r ?from)
      (not (vacant ?r ?to))
      (increase (total-cost) (hop-cost ?a)))))
