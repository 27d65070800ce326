; Domaine des routes : on se déplace d'une ville à l'autre.
(define (domain roads)
  (:requirements :strips)
  (:predicates (at ?x) (road ?x ?y))
  (:action move :parameters (?x ?y) ; déplacement
    :precondition (and (at ?x) (road ?x ?y))
    :effect (and (at ?y) (not (at ?x)))))
