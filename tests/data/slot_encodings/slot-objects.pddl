; The slots of domains/slots.pddl encoded with slot objects instead of a
; free-slot count, kept only to measure the two encodings (README.md here):
; each slotted zone has one object per slot, put-down-slotted chooses a free
; slot and pick-up-slotted frees the slot of the block it takes.

(define (domain robot-arm-workshop-slot-objects)
  (:requirements :strips :typing :negative-preconditions :action-costs)

  (:types
    arm block location slot - object)

  (:predicates
    ; --- fluents (see domain.pddl) ----------------------------------------
    (arm-empty ?a - arm)
    (holding ?a - arm ?b - block)
    (on-table ?b - block)
    (on ?b1 - block ?b2 - block)
    (clear ?b - block)
    (at ?b - block ?l - location)
    ; Slot ?s is free / holds the tower whose bottom block is ?b.
    (slot-free ?s - slot)
    (in-slot ?b - block ?s - slot)

    ; --- static facts -----------------------------------------------------
    (can-reach ?a - arm ?l - location)
    (can-place ?b - block ?l - location)
    (fits-on ?top - block ?bottom - block)
    (fragile ?b - block)
    ; Zone ?l has room for any number of towers.
    (unlimited ?l - location)
    ; Slot ?s belongs to zone ?l.
    (slot-of ?s - slot ?l - location))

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

  (:action pick-up-slotted
    :parameters (?a - arm ?b - block ?l - location ?s - slot)
    :precondition (and
      (arm-empty ?a)
      (can-reach ?a ?l)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (in-slot ?b ?s)
      (slot-of ?s ?l))
    :effect (and
      (holding ?a ?b)
      (not (arm-empty ?a))
      (not (on-table ?b))
      (not (at ?b ?l))
      (not (clear ?b))
      (slot-free ?s)
      (not (in-slot ?b ?s))
      (increase (total-cost) (move-cost ?b))))

  (:action put-down-slotted
    :parameters (?a - arm ?b - block ?l - location ?s - slot)
    :precondition (and
      (holding ?a ?b)
      (can-reach ?a ?l)
      (can-place ?b ?l)
      (slot-free ?s)
      (slot-of ?s ?l))
    :effect (and
      (arm-empty ?a)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (not (holding ?a ?b))
      (in-slot ?b ?s)
      (not (slot-free ?s))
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
