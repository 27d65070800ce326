; The sample domain of the assignment (section 3.3), copied verbatim except
; for this comment. It is kept to show its bug: pick-up does not delete
; (clear ?b), so a second arm may stack onto a block that is being held.
(define (domain blocks-world)
  (:requirements :strips :typing)

  (:types
    arm block location - object
  )

  (:predicates
    (arm-empty ?a - arm)
    (holding ?a - arm ?b - block)
    (on-table ?b - block)
    (on ?b1 - block ?b2 - block)
    (clear ?b - block)
    (at ?b - block ?l - location)
  )

  (:action pick-up
    :parameters (?a - arm ?b - block ?l - location)
    :precondition (and
      (arm-empty ?a)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
    )
    :effect (and
      (holding ?a ?b)
      (not (arm-empty ?a))
      (not (on-table ?b))
      (not (at ?b ?l))
    )
  )

  (:action put-down
    :parameters (?a - arm ?b - block ?l - location)
    :precondition (and
      (holding ?a ?b)
    )
    :effect (and
      (arm-empty ?a)
      (on-table ?b)
      (at ?b ?l)
      (clear ?b)
      (not (holding ?a ?b))
    )
  )

  (:action stack
    :parameters (?a - arm ?top - block ?bottom - block)
    :precondition (and
      (holding ?a ?top)
      (clear ?bottom)
    )
    :effect (and
      (arm-empty ?a)
      (on ?top ?bottom)
      (clear ?top)
      (not (holding ?a ?top))
      (not (clear ?bottom))
    )
  )

  (:action unstack
    :parameters (?a - arm ?top - block ?bottom - block)
    :precondition (and
      (arm-empty ?a)
      (on ?top ?bottom)
      (clear ?top)
    )
    :effect (and
      (holding ?a ?top)
      (clear ?bottom)
      (not (arm-empty ?a))
      (not (on ?top ?bottom))
      (not (clear ?top))
    )
  )
)
