<?xml version="1.0"?>
<!DOCTYPE x [<!ENTITY a "aaaaaaaa"><!ENTITY b "&a;&a;&a;&a;">]>
<PlusConfiguration>&b;</PlusConfiguration>
