float b1;
#iChannel1 "../cube/sky_{}.png"
