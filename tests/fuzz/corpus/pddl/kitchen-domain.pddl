(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :equality :conditional-effects)
  (:types
    sliceable - object
    fillable - object
    pickable - object
    food - pickable
    fruit - food
    apple - fruit
    tomato - fruit
    orange - fruit
    pear - fruit
    vegetable - food
    lettuce - vegetable
    potato - vegetable
    bread - food
    egg - food
    utensil - pickable
    cutter - utensil
    knife - cutter
    butterknife - cutter
    spatula - utensil
    ladle - utensil
    spoon - utensil
    fork - utensil
    tableware - pickable
    bowl - tableware
    cup - tableware
    mug - tableware
    plate - tableware
    cookware - pickable
    pan - cookware
    pot - cookware
    kettle - cookware
    stationery - pickable
    pencil - stationery
    pen - stationery
    openable - object
    singleslot - object
    receptacle - object
    container - receptacle
    fixedreceptacle - receptacle
    surface - fixedreceptacle
    countertop - surface
    diningtable - surface
    tvstand - surface
    storage - fixedreceptacle
    cabinet - storage
    drawer - storage
    appliance - fixedreceptacle
    fridge - appliance
    microwave - appliance
    toaster - appliance
    coffeemachine - appliance
    stoveburner - appliance
    juicer - appliance
    sinkbasin - fixedreceptacle
    garbagecan - fixedreceptacle
    toggleable - object
    lamp - toggleable
    desklamp - lamp
    floorlamp - lamp
    faucet - toggleable
    reachable - object
    place - reachable
  )
  ; t2r:also apple sliceable
  ; t2r:also tomato sliceable
  ; t2r:also lettuce sliceable
  ; t2r:also potato sliceable
  ; t2r:also bread sliceable
  ; t2r:also egg sliceable
  ; t2r:also bowl container
  ; t2r:also bowl fillable
  ; t2r:also cup container
  ; t2r:also cup fillable
  ; t2r:also mug container
  ; t2r:also mug fillable
  ; t2r:also plate container
  ; t2r:also pan container
  ; t2r:also pot container
  ; t2r:also pot fillable
  ; t2r:also kettle fillable
  ; t2r:also container reachable
  ; t2r:also fixedreceptacle place
  ; t2r:also cabinet openable
  ; t2r:also drawer openable
  ; t2r:also fridge openable
  ; t2r:also microwave openable
  ; t2r:also microwave toggleable
  ; t2r:also toaster singleslot
  ; t2r:also toaster toggleable
  ; t2r:also coffeemachine singleslot
  ; t2r:also coffeemachine toggleable
  ; t2r:also stoveburner singleslot
  ; t2r:also stoveburner toggleable
  ; t2r:also juicer singleslot
  ; t2r:also juicer toggleable
  ; t2r:also lamp place
  ; t2r:also faucet reachable
  (:predicates
    (handempty)
    (holding ?x - pickable)
    ; t2r:signature near reachable
    (near ?x - object)
    ; t2r:signature in pickable receptacle
    (in ?x - object ?r - object)
    ; t2r:signature closed receptacle
    (closed ?r - object)
    ; t2r:signature full receptacle
    (full ?r - object)
    ; t2r:signature on toggleable
    (on ?x - object)
    (feeds ?f - faucet ?s - sinkbasin)
    ; t2r:signature refuses receptacle pickable
    (refuses ?r - object ?x - pickable)
    (clean ?x - pickable)
    (dirty ?x - pickable)
    (hot ?x - pickable)
    (cold ?x - pickable)
    ; t2r:signature sliced sliceable
    (sliced ?x - object)
    ; t2r:signature filled fillable
    (filled ?x - object)
    ; t2r:signature coffee fillable
    (coffee ?x - object)
    (juiced ?x - fruit)
    (is-sliceable ?x - object)
    (is-fillable ?x - object)
    (is-openable ?x - object)
    (is-singleslot ?x - object)
    (is-receptacle ?x - object)
    (is-container ?x - object)
    (is-toggleable ?x - object)
    (is-reachable ?x - object)
    (is-place ?x - object)
  )
  ; t2r:type-predicate is-sliceable sliceable
  ; t2r:type-predicate is-fillable fillable
  ; t2r:type-predicate is-openable openable
  ; t2r:type-predicate is-singleslot singleslot
  ; t2r:type-predicate is-receptacle receptacle
  ; t2r:type-predicate is-container container
  ; t2r:type-predicate is-toggleable toggleable
  ; t2r:type-predicate is-reachable reachable
  ; t2r:type-predicate is-place place
  ; t2r:declare place goto
  ; t2r:declare pickable pick put
  ; t2r:declare openable open close
  ; t2r:declare toggleable toggleon toggleoff
  ; t2r:declare sliceable slice
  (:action goto
    :parameters (?p - object)
    :precondition (and (is-place ?p) (not (near ?p)))
    :effect (and (near ?p)
      (forall (?y - object) (when (and (is-reachable ?y) (not (= ?y ?p))) (and (not (near ?y)))))
      (forall (?c - object ?r - object) (when (and (is-container ?c) (is-receptacle ?r) (= ?r ?p) (in ?c ?r) (not (closed ?r))) (and (near ?c))))
      (forall (?f - faucet ?s - sinkbasin) (when (and (= ?s ?p) (feeds ?f ?s)) (and (near ?f))))))
  (:action pick
    :parameters (?x - pickable ?r - object)
    :precondition (and (is-receptacle ?r) (near ?r) (in ?x ?r) (not (closed ?r)) (handempty))
    :effect (and (holding ?x) (not (in ?x ?r)) (not (handempty))
      (forall (?s - object) (when (and (is-singleslot ?s) (= ?s ?r)) (and (not (full ?s)))))
      (forall (?c - object) (when (and (is-container ?c) (= ?c ?x)) (and (not (near ?c)))))))
  (:action put
    :parameters (?x - pickable ?r - object)
    :precondition (and (is-receptacle ?r) (holding ?x) (near ?r) (not (closed ?r)) (not (full ?r)) (not (refuses ?r ?x)))
    :effect (and (in ?x ?r) (handempty) (not (holding ?x))
      (forall (?s - object) (when (and (is-singleslot ?s) (= ?s ?r)) (and (full ?s))))
      (forall (?c - object) (when (and (is-container ?c) (= ?c ?x)) (and (near ?c))))
      (forall (?g - garbagecan) (when (and (= ?g ?r)) (and (dirty ?x) (not (clean ?x)))))))
  (:action open
    :parameters (?r - object)
    :precondition (and (is-openable ?r) (near ?r) (closed ?r))
    :effect (and (not (closed ?r))
      (forall (?c - object) (when (and (is-container ?c) (in ?c ?r)) (and (near ?c))))
      (forall (?m - microwave) (when (and (= ?m ?r)) (and (not (on ?m)))))))
  (:action close
    :parameters (?r - object)
    :precondition (and (is-openable ?r) (near ?r) (not (closed ?r)))
    :effect (and (closed ?r)
      (forall (?c - object) (when (and (is-container ?c) (in ?c ?r)) (and (not (near ?c)))))
      (forall (?f - fridge ?y - pickable) (when (and (= ?f ?r) (in ?y ?f)) (and (cold ?y) (not (hot ?y)))))
      (forall (?f - fridge ?c - object ?y - pickable) (when (and (is-container ?c) (= ?f ?r) (in ?c ?f) (in ?y ?c)) (and (cold ?y) (not (hot ?y)))))))
  (:action toggleon
    :parameters (?x - object)
    :precondition (and (is-toggleable ?x) (near ?x) (not (on ?x)))
    :effect (and (on ?x)
      (forall (?f - faucet ?s - sinkbasin ?y - pickable) (when (and (= ?f ?x) (feeds ?f ?s) (in ?y ?s)) (and (clean ?y) (not (dirty ?y)))))
      (forall (?f - faucet ?s - sinkbasin ?c - object) (when (and (is-fillable ?c) (= ?f ?x) (feeds ?f ?s) (in ?c ?s)) (and (filled ?c))))
      (forall (?m - microwave ?y - pickable) (when (and (= ?m ?x) (closed ?m) (in ?y ?m)) (and (hot ?y) (not (cold ?y)))))
      (forall (?m - microwave ?c - object ?y - pickable) (when (and (is-container ?c) (= ?m ?x) (closed ?m) (in ?c ?m) (in ?y ?c)) (and (hot ?y) (not (cold ?y)))))
      (forall (?t - toaster ?y - pickable) (when (and (= ?t ?x) (in ?y ?t)) (and (hot ?y) (not (cold ?y)))))
      (forall (?b - stoveburner ?c - cookware) (when (and (= ?b ?x) (in ?c ?b)) (and (hot ?c) (not (cold ?c)))))
      (forall (?b - stoveburner ?c - object ?y - pickable) (when (and (is-container ?c) (= ?b ?x) (in ?c ?b) (in ?y ?c)) (and (hot ?y) (not (cold ?y)))))
      (forall (?k - coffeemachine ?c - object) (when (and (is-fillable ?c) (= ?k ?x) (in ?c ?k)) (and (coffee ?c) (not (filled ?c)))))
      (forall (?j - juicer ?y - fruit) (when (and (= ?j ?x) (in ?y ?j)) (and (juiced ?y))))))
  (:action toggleoff
    :parameters (?x - object)
    :precondition (and (is-toggleable ?x) (near ?x) (on ?x))
    :effect (and (not (on ?x))))
  (:action slice
    :parameters (?x - object ?r - object ?k - cutter)
    :precondition (and (is-sliceable ?x) (is-receptacle ?r) (holding ?k) (near ?r) (in ?x ?r) (not (closed ?r)) (not (sliced ?x)))
    :effect (and (sliced ?x)))
)
