# Things a source description can name that its situation's `facts` must cover, with the
# prop kinds (or `kind.key=value`) that draw them. A description naming one of `words`
# needs a fact naming one of them too, and that fact must list a prop that shows it.
# Read by tests/sim/test_catalogue_facts.py.
bed: {words: [bed, beds], shown_by: [bed]}
curtain: {words: [curtain, curtains], shown_by: [curtain]}
cashier: {words: [cashier], shown_by: [person.role=cashier]}
till: {words: [till], shown_by: [till]}
syringe: {words: [syringe, syringes], shown_by: [syringes]}
swab: {words: [swab, swabs], shown_by: [swabs]}
granules: {words: [granules], shown_by: [granules]}
bottle: {words: [bottle, bottles], shown_by: [bottle]}
canister: {words: [canister, canisters], shown_by: [canister]}
cup: {words: [cup], shown_by: [cup]}
paper_cups: {words: [cups], shown_by: [infant.toy=cups, paper_cups]}
bowl: {words: [bowl], shown_by: [bowl]}
box: {words: [box, carton, cartons], shown_by: [box, fallen_box]}
phone_call: {words: [ear], shown_by: [person.holding=phone_call]}
phone: {words: [phone], shown_by: [person.holding=phone, person.holding=phone_call]}
coat: {words: [coat, coats], shown_by: [person.holding=coat]}
menu: {words: [menu], shown_by: [person.holding=menu, table.items=menu]}
sign: {words: [sign, signs], shown_by: [floor_sign, wall_sign]}
mop: {words: [mop], shown_by: [floor_sign.picture=mop, mop_bucket, person.holding=mop]}
piano: {words: [piano], shown_by: [piano]}
musician: {words: [musician], shown_by: [person.role=musician]}
lamp: {words: [lamp], shown_by: [cable.lamp=true, worker_on_ladder.task=ceiling_lamp]}
ceiling_panel: {words: [panel], shown_by: [worker_on_ladder.task=ceiling_panel]}
top_shelf: {words: [top], shown_by: [worker_on_ladder.task=top_shelf]}
ladder: {words: [stepladder, ladder], shown_by: [worker_on_ladder, ladder]}
trolley: {words: [trolley, trolleys], shown_by: [trolley, cart]}
wheelchair: {words: [wheelchair], shown_by: [wheelchair]}
nurse: {words: [nurse, nurses], shown_by: [person.role=nurse]}
waiter: {words: [waiter], shown_by: [person.role=waiter]}
patient: {words: [patient], shown_by: [person.role=patient, bed.occupant=patient]}
worker: {words: [worker], shown_by: [worker_on_ladder, person.role=worker]}
visitor: {words: [visitor, visitors], shown_by: [person.role=visitor]}
customer: {words: [customer, customers], shown_by: [person.role=customer]}
child: {words: [child, toddler, baby], shown_by: [infant]}
packet: {words: [packet], shown_by: [infant.toy=packet, packet]}
napkin: {words: [napkin], shown_by: [napkin]}
cane: {words: [cane], shown_by: [cane]}
chair: {words: [chair, chairs], shown_by: [chair, person.pose=sitting]}
basket: {words: [baskets, basket], shown_by: [person.holding=basket]}
bag: {words: [bags], shown_by: [person.holding=bag, person.holding=packing]}
tray: {words: [tray], shown_by: [person.holding=tray]}
clipboard: {words: [clipboard], shown_by: [person.holding=clipboard]}
tape: {words: [tape, rope], shown_by: [barrier]}
puddle: {words: [puddle, water], shown_by: [puddle]}
liquid: {words: [liquid, oil, soup], shown_by: [spill]}
sticker: {words: [sticker], shown_by: [floor_sticker]}
arrow: {words: [arrow], shown_by: [floor_sticker.arrow=up, floor_sticker.arrow=left, floor_sticker.arrow=right, floor_sticker.arrow=shelf]}
tiles: {words: [studded], shown_by: [tactile_paving]}
cable: {words: [cable], shown_by: [cable]}
symbol: {words: [symbol, diamond], shown_by: [fallen_box]}
bucket: {words: [bucket], shown_by: [mop_bucket]}
