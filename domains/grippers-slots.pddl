; The robot-arm workshop domain with two-gripper arms and table slots, for
; armplan scenarios in which some arm has `grippers = 2` and some zone has
; `slots = N` (and no arm travels; domains/travel-slots.pddl adds travel).
;
; It is domains/grippers.pddl, predicate for predicate and action for
; action, with the slots of domains/slots.pddl: read those files for the
; grippers (which gripper takes a small block, why the left one first),
; the slots (why a free-slot count rather than slot objects), and, through
; domain.pddl, reach, forbidden zones, sizes, fragility, costs and why a
; held block is not clear. armplan writes problems of this domain only
; when a scenario has both features, so the problems of every other
; scenario, and their plans, stay those of their own domain.
;
; Combining the two. A zone is (unlimited ?l) or has (free-slots ?l ?n),
; as in domains/slots.pddl. Every table action of grippers.pddl (pick-up
; and put-down, and their -left, -right and -both forms) needs
; (unlimited ?l) and has a slotted twin on slotted zones, named with
; -slotted before the gripper: pick-up-slotted, put-down-slotted-left,
; pick-up-slotted-both... whose two extra arguments are the zone's free
; slots before and after. A block that is not small takes one slot like
; any tower; a small block in either gripper takes its own slot when put
; down, so a two-gripper arm can empty a slotted zone of two small blocks
; and carry both while their slots stay free. stack and unstack, in every
; form, never change the number of towers and are those of
; domains/grippers.pddl. One-gripper arms' steps are those of
; domains/slots.pddl, so a plan reads the same whichever domain it is in.
;
; Fast Downward fragment: STRIPS with typing, action costs, and negative
; preconditions on the static predicates fragile and small only.

(define (domain robot-arm-workshop-grippers-slots)
  (:requirements :strips :typing :negative-preconditions :action-costs)

  (:types
    arm block location count - object)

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
    ; Zone ?l has ?n free slots (exactly one such fact per slotted zone,
    ; see domains/slots.pddl).
    (free-slots ?l - location ?n - count)

    ; --- static facts -----------------------------------------------------
    (can-reach ?a - arm ?l - location)
    (can-place ?b - block ?l - location)
    (fits-on ?top - block ?bottom - block)
    (fragile ?b - block)
    ; ?b fits in one gripper of a two-gripper arm.
    (small ?b - block)
    ; Zone ?l has room for any number of towers.
    (unlimited ?l - location)
    ; ?n2 = ?n1 + 1.
    (next ?n1 - count ?n2 - count))

  (:functions
    (total-cost) - number
    (move-cost ?b - block) - number)

  ; --- one-gripper arms: the actions of domain.pddl ------------------------

  ; Take ?b from the table in the unlimited zone ?l. ?b must be the whole
  ; tower (clear).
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
      ; A held block is not clear (see the predicate's comment).
      (not (clear ?b))
      (increase (total-cost) (move-cost ?b))))

  ; Put the held block ?b on the table in the unlimited zone ?l, as a new
  ; tower.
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
      (clear ?b)
      (unlimited ?l))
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
      (can-place ?b ?l)
      (unlimited ?l))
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
      (clear ?b)
      (unlimited ?l))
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
      (can-place ?b ?l)
      (unlimited ?l))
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
      (clear ?b)
      (unlimited ?l))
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
      (can-place ?b ?l)
      (unlimited ?l))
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
      (increase (total-cost) (move-cost ?top))))

  ; --- slotted zones: the table actions above, on a zone with slots -----

  ; pick-up from the table of the slotted zone ?l: the block's slot
  ; becomes free, the free slots go from ?before to ?after = ?before + 1.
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
      ; A held block is not clear (see the predicate's comment).
      (not (clear ?b))
      (free-slots ?l ?after)
      (not (free-slots ?l ?before))
      (increase (total-cost) (move-cost ?b))))

  ; put-down as a new tower on the slotted zone ?l, in a free slot: the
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

  ; pick-up-left from the table of the slotted zone ?l: the block's slot
  ; becomes free, the free slots go from ?before to ?after = ?before + 1.
  (:action pick-up-slotted-left
    :parameters (?a - arm ?b - block ?l - location ?before - count ?after - count)
    :precondition (and
      (free-left ?a)
      (small ?b)
      (can-reach ?a ?l)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (free-slots ?l ?before)
      (next ?before ?after))
    :effect (and
      (in-left ?a ?b)
      (busy-left ?a)
      (not (free-left ?a))
      (not (on-table ?b))
      (not (at ?b ?l))
      (not (clear ?b))
      (free-slots ?l ?after)
      (not (free-slots ?l ?before))
      (increase (total-cost) (move-cost ?b))))

  ; put-down-left as a new tower on the slotted zone ?l, in a free slot: the
  ; free slots go from ?before to ?after = ?before - 1.
  (:action put-down-slotted-left
    :parameters (?a - arm ?b - block ?l - location ?before - count ?after - count)
    :precondition (and
      (in-left ?a ?b)
      (small ?b)
      (can-reach ?a ?l)
      (can-place ?b ?l)
      (free-slots ?l ?before)
      (next ?after ?before))
    :effect (and
      (free-left ?a)
      (not (busy-left ?a))
      (not (in-left ?a ?b))
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (free-slots ?l ?after)
      (not (free-slots ?l ?before))
      (increase (total-cost) (move-cost ?b))))

  ; pick-up-right from the table of the slotted zone ?l: the block's slot
  ; becomes free, the free slots go from ?before to ?after = ?before + 1.
  (:action pick-up-slotted-right
    :parameters (?a - arm ?b - block ?l - location ?before - count ?after - count)
    :precondition (and
      (free-right ?a)
      (busy-left ?a)
      (small ?b)
      (can-reach ?a ?l)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (free-slots ?l ?before)
      (next ?before ?after))
    :effect (and
      (in-right ?a ?b)
      (not (free-right ?a))
      (not (on-table ?b))
      (not (at ?b ?l))
      (not (clear ?b))
      (free-slots ?l ?after)
      (not (free-slots ?l ?before))
      (increase (total-cost) (move-cost ?b))))

  ; put-down-right as a new tower on the slotted zone ?l, in a free slot: the
  ; free slots go from ?before to ?after = ?before - 1.
  (:action put-down-slotted-right
    :parameters (?a - arm ?b - block ?l - location ?before - count ?after - count)
    :precondition (and
      (in-right ?a ?b)
      (small ?b)
      (can-reach ?a ?l)
      (can-place ?b ?l)
      (free-slots ?l ?before)
      (next ?after ?before))
    :effect (and
      (free-right ?a)
      (not (in-right ?a ?b))
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (free-slots ?l ?after)
      (not (free-slots ?l ?before))
      (increase (total-cost) (move-cost ?b))))

  ; pick-up-both from the table of the slotted zone ?l: the block's slot
  ; becomes free, the free slots go from ?before to ?after = ?before + 1.
  (:action pick-up-slotted-both
    :parameters (?a - arm ?b - block ?l - location ?before - count ?after - count)
    :precondition (and
      (free-left ?a)
      (free-right ?a)
      (not (small ?b))
      (can-reach ?a ?l)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (free-slots ?l ?before)
      (next ?before ?after))
    :effect (and
      (in-left ?a ?b)
      (in-right ?a ?b)
      (busy-left ?a)
      (not (free-left ?a))
      (not (free-right ?a))
      (not (on-table ?b))
      (not (at ?b ?l))
      (not (clear ?b))
      (free-slots ?l ?after)
      (not (free-slots ?l ?before))
      (increase (total-cost) (move-cost ?b))))

  ; put-down-both as a new tower on the slotted zone ?l, in a free slot: the
  ; free slots go from ?before to ?after = ?before - 1.
  (:action put-down-slotted-both
    :parameters (?a - arm ?b - block ?l - location ?before - count ?after - count)
    :precondition (and
      (in-left ?a ?b)
      (in-right ?a ?b)
      (can-reach ?a ?l)
      (can-place ?b ?l)
      (free-slots ?l ?before)
      (next ?after ?before))
    :effect (and
      (free-left ?a)
      (free-right ?a)
      (not (busy-left ?a))
      (not (in-left ?a ?b))
      (not (in-right ?a ?b))
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (free-slots ?l ?after)
      (not (free-slots ?l ?before))
      (increase (total-cost) (move-cost ?b)))))
